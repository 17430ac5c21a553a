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

.PHONY: deps configure build test run bench format lint check-format clean evaluate evaluate-extra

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

# The study (go2_rescue/README.md, "Evaluation"); resumable: a rerun skips the trials this code
# version finished (results of another version are rerun).
#   make evaluate        the paper's study: S1, S2 x sa ig nf ra x 20 runs -> build/study, docs/results.md
#   make evaluate-extra  10 generated hard worlds x 4 methods x 3 runs, and sa's ablation on S2 x 10 runs
EVALUATE = set +u; source $(DEVEL)/setup.bash; set -u; rosrun go2_rescue evaluate
STUDY_DIRS = $(BUILD)/study $(BUILD)/study_extra $(BUILD)/study_ablation
EXTRA_SEEDS ?= 101 102 103 104 105 106 107 108 109 110

evaluate: build
	$(EVALUATE) --scenarios s1 s2 --methods sa ig nf ra --runs 20 --jobs $(JOBS) --out $(BUILD)/study \
	  --name "Paper study: S1 and S2" --docs docs/results.md --report-dirs $(wordlist 2,3,$(STUDY_DIRS))

evaluate-extra: build
	@mkdir -p $(BUILD)/worlds
	@set +u; source $(DEVEL)/setup.bash; set -u; for s in $(EXTRA_SEEDS); do \
	  rosrun go2_rescue generate_scenario --difficulty hard --seed $$s -o $(BUILD)/worlds/hard_$$s.yaml || exit 1; done
	$(EVALUATE) --scenarios $(foreach s,$(EXTRA_SEEDS),$(BUILD)/worlds/hard_$(s).yaml) --methods sa ig nf ra --runs 3 \
	  --jobs $(JOBS) --out $(BUILD)/study_extra --name "Generalisation: 10 generated hard worlds (seeds $(EXTRA_SEEDS))"
	$(EVALUATE) --scenarios s2 --ablate --runs 10 --jobs $(JOBS) --out $(BUILD)/study_ablation \
	  --name "Ablation of sa on S2"
	$(EVALUATE) --docs-only --out $(BUILD)/study --report-dirs $(wordlist 2,3,$(STUDY_DIRS)) --docs docs/results.md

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
