#!/usr/bin/env bash
# Installs every Debian bookworm package tac2motion needs. Idempotent: packages
# already present are skipped, so `make test` can call it on every run.
set -euo pipefail

# Each package is listed next to the code that needs it (see README "Dependencies").
packages=(
  build-essential cmake pkg-config ccache     # toolchain
  libmujoco-dev libqhull-dev                  # sim/: physics (its CMake config needs qhull)
  libeigen3-dev                               # model/, optimization/: linear algebra
  libsundials-dev                             # model/: CVODE for the stiff friction states
  coinor-libipopt-dev                         # optimization/: gait NLP
  libnlopt-cxx-dev                            # optimization/: derivative-free tuning
  libceres-dev                                # optimization/: grasp IK least squares
  libtorch-dev libopenblas0-pthread           # rl/: PPO (OpenBLAS is 3-4x faster than ATLAS)
  zlib1g-dev                                  # rl/: CRC-32 of the policy files' zip entries
  libgloo-dev                                 # rl/distributed/: headers of libtorch's c10d Gloo
    libfastrtps-dev fastddsgen                  # hw/: DDS bridge
    openssl                                     # hw/: test PKI for DDS Security
  libroscpp-dev libsensor-msgs-dev libtrajectory-msgs-dev  # hw/ros/: ros-adapter (ROS 1)
    ros-core python3-sensor-msgs python3-trajectory-msgs  # tests/hw: roscore, rostopic echo
  jupyter-nbconvert python3-ipykernel python3-nbformat  # notebooks/ (make notebooks)
    python3-matplotlib python3-pandas           # notebooks/: plots and tables
  python3-dev pybind11-dev python3-numpy      # python/: `import tac2motion`
    python3-torch                             # tests/python, examples/: torch.jit.load, PPO
    python3-opencv                            # policy export --out X.onnx: its check (DNN)
    chromium                                  # tests/apps: the report rendered headless
  libegl-dev libegl-mesa0 libgl1-mesa-dri ffmpeg  # render: headless EGL + video
  libyaml-cpp-dev                             # configs
  libspdlog-dev                               # logging
  libcli11-dev                                # command line
  libgtest-dev libgmock-dev libbenchmark-dev  # tests and benchmarks
  clang libclang-rt-14-dev                    # tests/fuzz: libFuzzer + ASan/UBSan
  clang-format clang-tidy                     # make lint
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
echo "install-deps: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"

# libtorch links the generic libblas.so.3; point the alternative at OpenBLAS's
# pthread build so matrix products use all cores.
if command -v update-alternatives >/dev/null; then
  for alt in libblas.so.3-x86_64-linux-gnu liblapack.so.3-x86_64-linux-gnu; do
    target=$(update-alternatives --list "$alt" 2>/dev/null | grep openblas-pthread | head -1 || true)
    if [ -n "$target" ]; then $SUDO update-alternatives --set "$alt" "$target" >/dev/null; fi
  done
fi
echo "install-deps: done"
