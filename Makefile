# go2_rescue: one-command install, build, test, run and bench.
#   make test   install missing Debian packages, build Release, run every gtest + rostest
#   make run    the S2 mission headless with method:=sa, then the mission summary
#   make bench  every benchmark, one table (JSON in build/bench/)
#   make format / make lint   clang-format over our C++
SHELL := /bin/bash
# Debian's ROS Python modules are only visible to Debian's interpreter.
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
export ROS_HOME ?= $(CURDIR)/build/ros_home
export ROS_LOG_DIR ?= $(CURDIR)/build/ros_home/log
export CCACHE_DIR ?= $(HOME)/.cache/ccache
# Paths inside the checkout hash relative, so clones and worktrees share the cache.
export CCACHE_BASEDIR ?= $(CURDIR)

BUILD   := $(CURDIR)/build
DEVEL   := $(CURDIR)/devel
JOBS    ?= $(shell nproc)
LAUNCHER := $(shell command -v ccache >/dev/null 2>&1 && echo -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
CXX_SOURCES = $(shell git ls-files --cached --others --exclude-standard -- '*.cpp' '*.h' '*.hpp' 2>/dev/null)

.PHONY: deps configure build test run bench format lint check-format clean

deps:
	@bash scripts/install_deps.sh

configure: deps
	@# catkin caches PYTHONPATH at configure time only for folders that exist then
	@mkdir -p $(BUILD) $(ROS_LOG_DIR) $(DEVEL)/lib/python3/dist-packages
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release -DPYTHON_EXECUTABLE=/usr/bin/python3 \
	  -DCATKIN_DEVEL_PREFIX=$(DEVEL) -DCATKIN_ENABLE_TESTING=ON $(LAUNCHER) >$(BUILD)/configure.log 2>&1 \
	  || { tail -40 $(BUILD)/configure.log; echo "configure failed (full log: build/configure.log)"; exit 1; }

build: configure
	cmake --build $(BUILD) -- -j$(JOBS) --no-print-directory
	cmake --build $(BUILD) --target tests -- -j$(JOBS) --no-print-directory

test: build check-format
	@bash scripts/run_tests.sh $(BUILD) $(DEVEL)

run: build
	@bash scripts/run_mission.sh $(DEVEL)

bench: build
	@bash scripts/run_bench.sh $(BUILD) $(DEVEL)

format:
	clang-format -i $(CXX_SOURCES)

check-format lint:
	@command -v clang-format >/dev/null || { echo "clang-format missing: run scripts/install_deps.sh"; exit 1; }
	@if [ -n "$(CXX_SOURCES)" ]; then \
	  clang-format --dry-run -Werror $(CXX_SOURCES) 2>/tmp/go2_format.log || \
	  { head -30 /tmp/go2_format.log; echo "unformatted C++ (run 'make format')"; exit 1; }; fi
	@echo "format: $(words $(CXX_SOURCES)) C++ files clean"

clean:
	rm -rf $(BUILD) $(DEVEL)
