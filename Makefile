# coactive: thin entry points. Every ROS command runs with Debian's /usr/bin/python3 first on PATH
# (the pyenv python3 has no catkin_pkg or rospy).
SHELL := /bin/bash
ROOT := $(abspath $(dir $(lastword $(MAKEFILE_LIST))))
WS := $(ROOT)/catkin_ws
export PATH := /usr/bin:/bin:/usr/sbin:/sbin:$(PATH)
JOBS ?= 2
CATKIN := cd $(WS) && catkin_make -DCMAKE_BUILD_TYPE=Release -j$(JOBS)
ROSENV := source $(WS)/devel/setup.bash

.PHONY: all deps build test bench clean

all: build

deps:
	@bash $(ROOT)/scripts/install_deps.sh

build: deps
	$(CATKIN)

test: build
	$(CATKIN) run_tests
	cd $(WS) && catkin_test_results --verbose build/test_results

# Benchmarks (not part of the tests): every bench_* binary, results under results/bench/.
bench: build
	$(ROSENV) && bash $(ROOT)/scripts/run_benchmarks.sh

clean:
	rm -rf $(WS)/build $(WS)/devel
