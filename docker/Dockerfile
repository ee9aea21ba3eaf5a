# minder in a container. Multi-stage: compile on Debian 12, run on a slim Debian 12 holding only
# the runtime libraries. Build from the repository root:
#
#   docker build -f docker/Dockerfile -t minder .                       # the server image
#   docker build -f docker/Dockerfile --target replay-test -t minder-replay-test .
#
# Both base images are arguments, so machines without Docker Hub can pass their own Debian 12
# (scripts/container-replay-test.sh imports one made by debootstrap). By default the server runs
# the simulated robot with every device on its simulator (docker/compose.yaml).
#
# The build stage compiles only what the image ships (minderd, minder-eval): no test suite, no
# benchmarks, so neither GoogleTest nor Google Benchmark is installed. libblas-dev and
# liblapack-dev are only recommended by libdlib-dev, but dlib's CMake config links their .so. It compiles through ccache
# with CCACHE_DIR=/ccache; a builder that mounts a cache there (podman build -v DIR:/ccache, as
# scripts/container-replay-test.sh does) reuses it, a plain docker build simply starts cold.
ARG BUILD_IMAGE=debian:bookworm
ARG BASE_IMAGE=debian:bookworm-slim

FROM ${BUILD_IMAGE} AS build
ARG DEBIAN_FRONTEND=noninteractive
RUN apt-get update -q \
 && apt-get install -y -q --no-install-recommends \
      cmake g++ make pkg-config ccache \
      libboost1.81-dev libopencv-dev libopencv-contrib-dev \
      libeigen3-dev nlohmann-json3-dev libsqlite3-dev libssl-dev libdlib-dev prometheus-cpp-dev \
      libmosquitto-dev \
      libblas-dev liblapack-dev \
 && apt-get clean && rm -rf /var/lib/apt/lists/*
# Only the folders the executables are built from, so editing tests, scripts or goldens does not
# invalidate the compile layer. The source sits at /src with the build in /src/build, and ccache
# rewrites paths below CCACHE_BASEDIR to relative ones: objects compiled in any checkout laid
# out the same way (<checkout>/build) are shared.
WORKDIR /src
COPY CMakeLists.txt /src/
COPY cmake /src/cmake
COPY common /src/common
COPY core /src/core
COPY hardware /src/hardware
COPY api /src/api
COPY server /src/server
COPY web /src/web
ENV CCACHE_DIR=/ccache CCACHE_BASEDIR=/src
# JOBS empty = every core the builder has.
ARG JOBS=
RUN cmake -S /src -B /src/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr/local \
      -DMINDER_BUILD_TESTS=OFF -DCMAKE_CXX_COMPILER_LAUNCHER=ccache \
 && cmake --build /src/build -j"${JOBS:-$(nproc)}" --target minderd minder-eval \
 && ccache --show-stats

FROM ${BASE_IMAGE} AS runtime
ARG DEBIAN_FRONTEND=noninteractive
# The shared libraries the executables link (ldd build/bin/minderd), the Haar cascades and dlib's
# models; no compiler, no headers. The simulated robot's faces are the photographs among
# libdlib19.1's examples (sim.face_dir), which the official slim image's dpkg excludes with the
# rest of /usr/share/doc: a later path-include keeps them.
RUN echo 'path-include=/usr/share/doc/libdlib19.1/examples/faces/*' > /etc/dpkg/dpkg.cfg.d/zz-minder-sim-faces \
 && apt-get update -q \
 && apt-get install -y -q --no-install-recommends \
      libopencv-core406 libopencv-imgproc406 libopencv-imgcodecs406 libopencv-videoio406 \
      libopencv-objdetect406 libopencv-dnn406 libopencv-video406 libopencv-calib3d406 \
      libopencv-features2d406 libopencv-flann406 libopencv-contrib406 \
      libdlib19.1 libsqlite3-0 libssl3 libprometheus-cpp-core1.0 opencv-data libdlib-data \
      libmosquitto1 \
 && apt-get clean && rm -rf /var/lib/apt/lists/*
COPY --from=build /src/build/bin/minderd /src/build/bin/minder-eval /usr/local/bin/
# The dashboard, where the server looks for it when installed (CMAKE_INSTALL_PREFIX above).
COPY web /usr/local/share/minder/web
COPY docker/sim-config.json /etc/minder/sim.json
RUN useradd --system --create-home --home-dir /var/lib/minder minder
USER minder
ENV MINDER_DATA=/var/lib/minder
EXPOSE 8080
# A non-loopback listener needs a token: pass MINDER_TOKEN (compose.yaml insists on one).
ENTRYPOINT ["minderd", "--data-dir", "/var/lib/minder", "--listen", "0.0.0.0:8080"]
CMD ["--config", "/etc/minder/sim.json", "--source", "sim"]

# The replay tests on the runtime image: every golden recording under tests/data/replay is
# replayed by the shipped minder-eval and compared with its expected output (docker/run-replay-tests.sh).
FROM runtime AS replay-test
COPY tests/data/replay /usr/local/share/minder/replay
COPY docker/run-replay-tests.sh /usr/local/bin/run-replay-tests
ENTRYPOINT []
CMD ["run-replay-tests", "/usr/local/share/minder/replay"]
