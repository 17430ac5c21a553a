# catkin_python_setup() installs the evaluator's Python package (src/go2_rescue_eval).
from setuptools import setup
from catkin_pkg.python_setup import generate_distutils_setup

setup(**generate_distutils_setup(packages=["go2_rescue_eval"], package_dir={"": "src"}))
