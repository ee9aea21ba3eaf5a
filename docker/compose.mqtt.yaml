# minderd with a Mosquitto broker beside it: the simulated robot (as in compose.yaml) publishes
# its events, presence state and Home Assistant discovery on the broker (docs/mqtt.md).
#
#   MINDER_TOKEN=$(openssl rand -hex 16) docker compose -f docker/compose.mqtt.yaml up --build
#   mosquitto_sub -h 127.0.0.1 -t 'minder/#' -t 'homeassistant/#' -v
#
# The broker listens on 127.0.0.1:1883 of the host; point Home Assistant's MQTT integration at
# it. minderd's config is docker/mqtt-config.json (mounted read-only); minderd waits for the
# broker by itself (it reconnects with backoff), so start order does not matter.
services:
  mosquitto:
    build:
      context: ..
      dockerfile: docker/broker.Dockerfile
    image: minder-mosquitto:latest
    ports:
      - "127.0.0.1:1883:1883"
    restart: unless-stopped

  minder:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: runtime
    image: minder:latest
    command: ["--config", "/etc/minder/mqtt.json", "--source", "sim"]
    environment:
      MINDER_TOKEN: ${MINDER_TOKEN:?set MINDER_TOKEN}
    ports:
      - "127.0.0.1:8080:8080"
    volumes:
      - minder-data:/var/lib/minder
      - ./mqtt-config.json:/etc/minder/mqtt.json:ro
    depends_on:
      - mosquitto
    restart: unless-stopped

volumes:
  minder-data:
