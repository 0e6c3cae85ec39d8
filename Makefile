# coactive: thin entry points. Every ROS command runs with Debian's /usr/bin/python3 first on PATH
# (the pyenv python3 has no catkin_pkg or rospy).
SHELL := /bin/bash
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
WS := $(ROOT)/catkin_ws
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
JOBS ?= 2
# Where the system has control_msgs (a ROS distribution's), the build uses it and skips the bundled copy
# (src/control_msgs; Debian 12 has none, so there it is built).
SYSTEM_CONTROL_MSGS := $(firstword $(wildcard /opt/ros/*/share/control_msgs/package.xml /usr/share/control_msgs/package.xml))
CATKIN_FLAGS := $(if $(SYSTEM_CONTROL_MSGS),-DCATKIN_BLACKLIST_PACKAGES=control_msgs,-DCATKIN_BLACKLIST_PACKAGES=)
CATKIN := cd $(WS) && catkin_make -DCMAKE_BUILD_TYPE=Release $(CATKIN_FLAGS) -j$(JOBS)
ROSENV := source $(WS)/devel/setup.bash

.PHONY: all deps audit build test bench candidates eval study demo record clean

all: build

deps:
	@bash $(ROOT)/scripts/install_deps.sh

# Fails, naming the culprit, when the project uses anything a Debian package outside deps/debian-packages.txt provides
# (Python modules, CMake packages, headers, programs, ROS packages), so extra packages on this machine cannot hide a
# missing install step.
audit: deps
	/usr/bin/python3 $(ROOT)/scripts/audit_deps.py

# The devel space's python directory must exist before the first configure: catkin snapshots the environment for
# run_tests then (build/catkin_generated/setup_cached.sh) and leaves out directories that do not exist yet, and the
# python rostests would then not find the generated coactive_msgs modules.
build: deps
	mkdir -p $(WS)/devel/lib/python3/dist-packages
	$(CATKIN)

test: audit build
	$(CATKIN) run_tests
	cd $(WS) && catkin_test_results --verbose build/test_results

# Benchmarks (not part of the tests): every bench_* binary, results under results/bench/.
bench: build
	$(ROSENV) && bash $(ROOT)/scripts/run_benchmarks.sh

# The evaluation's candidate sets: sampled once per task by the planner library, cached under results/cache/.
candidates: build
	$(ROSENV) && $(WS)/devel/lib/coactive_sim/coactive_candidates --repo $(ROOT)

# The paper's evaluation on simulated users (offline, cached candidates; samples only missing or stale ones):
# CSV, report.md and PNG plots under results/eval/.
eval: build
	$(ROSENV) && $(WS)/devel/lib/coactive_sim/coactive_candidates --repo $(ROOT) --missing-only
	$(ROSENV) && $(WS)/devel/lib/coactive_sim/coactive_eval --repo $(ROOT)
	/usr/bin/python3 $(ROOT)/src/coactive_sim/scripts/plot_eval.py $(ROOT)/results/eval

# The simulated user study online: every user profile teaches every task through planner_node, learner_node and
# proposer_node (launch/user_study.launch; grocery on Baxter with zero-G, household on the PR2 with interactive
# corrections); results under results/study/.
study: build
	$(ROSENV) && /usr/bin/python3 $(ROOT)/src/coactive_demo/scripts/run_study.py $(ROOT)

# The main job: a simulated person trains the robot through the real interfaces (launch/demo.launch, headless, with
# Rviz stills from an offscreen display); per-task progress on the terminal, results under results/demo/.
demo: build
	$(ROSENV) && /usr/bin/python3 $(ROOT)/src/coactive_demo/scripts/run_demo.py $(ROOT)

# Films a trajectory before and after learning in offscreen Rviz (like the paper's Figs. 10/11): results/record/.
record: build
	$(ROSENV) && /usr/bin/python3 $(ROOT)/src/coactive_demo/scripts/run_record.py $(ROOT)

clean:
	rm -rf $(WS)/build $(WS)/devel
