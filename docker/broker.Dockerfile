# A Mosquitto broker from Debian's own package, for docker/compose.mqtt.yaml. Build from the
# repository root: docker build -f docker/broker.Dockerfile -t minder-mosquitto .
ARG BASE_IMAGE=debian:bookworm-slim
FROM ${BASE_IMAGE}
ARG DEBIAN_FRONTEND=noninteractive
RUN apt-get update -q \
 && apt-get install -y -q --no-install-recommends mosquitto \
 && apt-get clean && rm -rf /var/lib/apt/lists/*
COPY docker/mosquitto.conf /etc/mosquitto/minder.conf
USER mosquitto
EXPOSE 1883
ENTRYPOINT ["mosquitto", "-c", "/etc/mosquitto/minder.conf"]
