"""python3 -m go2_rescue_eval ... == rosrun go2_rescue evaluate ... (used by Slurm job arrays)."""
import sys

from .cli import main

sys.exit(main())
