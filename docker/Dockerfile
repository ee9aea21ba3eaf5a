# minder in a container. Multi-stage: compile on Debian 12, run on a slim Debian 12 holding only
# the runtime libraries. Build from the repository root:
#
#   docker build -f docker/Dockerfile -t minder .                       # the server image
#   docker build -f docker/Dockerfile --target replay-test -t minder-replay-test .
#
# Both base images are arguments, so machines without Docker Hub can pass their own Debian 12
# (scripts/container-replay-test.sh imports one made by debootstrap). By default the server runs
# on the synthetic camera with every device on its simulator (docker/compose.yaml).
ARG BUILD_IMAGE=debian:bookworm
ARG BASE_IMAGE=debian:bookworm-slim

FROM ${BUILD_IMAGE} AS build
ARG DEBIAN_FRONTEND=noninteractive
RUN apt-get update -q \
 && apt-get install -y -q --no-install-recommends \
      cmake g++ make pkg-config \
      libboost1.81-dev libopencv-dev libopencv-contrib-dev opencv-data \
      libeigen3-dev nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev \
      libsqlite3-dev libdlib-dev libdlib-data \
 && rm -rf /var/lib/apt/lists/*
WORKDIR /src
COPY . /src
# Only what the image ships and the replay tests need, not the whole test suite.
ARG JOBS=2
RUN cmake -S /src -B /build -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr/local \
 && cmake --build /build -j${JOBS} --target minderd minder-eval minder-devsim \
      test_server_replay test_server_replay_expect test_server_recording_errors test_hardware_record_ports \
 && cmake --install /build

FROM ${BASE_IMAGE} AS runtime
ARG DEBIAN_FRONTEND=noninteractive
# The shared libraries the executables link (ldd build/bin/minderd), the Haar cascades and dlib's
# models; no compiler, no headers.
RUN apt-get update -q \
 && apt-get install -y -q --no-install-recommends \
      libopencv-core406 libopencv-imgproc406 libopencv-imgcodecs406 libopencv-videoio406 \
      libopencv-objdetect406 libopencv-dnn406 libopencv-video406 libopencv-calib3d406 \
      libopencv-features2d406 libopencv-flann406 libopencv-contrib406 \
      libdlib19.1 libsqlite3-0 opencv-data libdlib-data \
 && rm -rf /var/lib/apt/lists/*
COPY --from=build /usr/local/bin/minderd /usr/local/bin/minder-eval /usr/local/bin/minder-devsim /usr/local/bin/
COPY --from=build /usr/local/share/minder /usr/local/share/minder
COPY docker/sim-config.json /etc/minder/sim.json
RUN useradd --system --create-home --home-dir /var/lib/minder minder
USER minder
ENV MINDER_DATA=/var/lib/minder
EXPOSE 8080
# A non-loopback listener needs a token: pass MINDER_TOKEN (compose.yaml insists on one).
ENTRYPOINT ["minderd", "--data-dir", "/var/lib/minder", "--listen", "0.0.0.0:8080"]
CMD ["--config", "/etc/minder/sim.json", "--source", "synthetic"]

# The replay tests on the runtime image: the test programs look for their executables and data
# where the build stage had them (/build/bin, /src/tests/data), so they are copied to those paths.
FROM runtime AS replay-test
COPY --from=build /build/bin/minderd /build/bin/minder-eval /build/bin/test_server_replay \
     /build/bin/test_server_replay_expect /build/bin/test_server_recording_errors /build/bin/test_hardware_record_ports \
     /build/bin/
COPY tests/data/replay /src/tests/data/replay
COPY docker/run-replay-tests.sh /usr/local/bin/run-replay-tests
ENTRYPOINT []
CMD ["run-replay-tests"]
