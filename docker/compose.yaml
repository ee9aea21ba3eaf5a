# minderd in a container. Default: the simulated robot (`--source sim`: the camera rendered from a
# simulated room, every device on its byte-exact simulator). Needs a token because it listens on
# all interfaces:
#
#   MINDER_TOKEN=$(openssl rand -hex 16) docker compose -f docker/compose.yaml up --build
#
# then open http://127.0.0.1:8080. For the real robot, uncomment the `robot` service below and run
# `docker compose -f docker/compose.yaml --profile robot up robot`.
services:
  minder:
    build:
      context: ..
      dockerfile: docker/Dockerfile
      target: runtime
    image: minder:latest
    environment:
      MINDER_TOKEN: ${MINDER_TOKEN:?set MINDER_TOKEN}
    ports:
      - "127.0.0.1:8080:8080"
    volumes:
      - minder-data:/var/lib/minder
    restart: unless-stopped

  # robot:
  #   profiles: ["robot"]
  #   image: minder:latest
  #   environment:
  #     MINDER_TOKEN: ${MINDER_TOKEN:?set MINDER_TOKEN}
  #   # Your config with the real ports, e.g. {"devices": {"ptz": {"port": "/dev/ttyUSB0"}, ...}}
  #   command: ["--config", "/etc/minder/robot.json", "--source", "camera:/dev/video0"]
  #   volumes:
  #     - minder-data:/var/lib/minder
  #     - ./robot.json:/etc/minder/robot.json:ro
  #   devices:
  #     - /dev/ttyUSB0:/dev/ttyUSB0   # PTZ (VISCA)
  #     - /dev/ttyUSB1:/dev/ttyUSB1   # wheel motors (servo controller)
  #     - /dev/ttyUSB2:/dev/ttyUSB2   # sonar (rFLEX)
  #     - /dev/ttyACM0:/dev/ttyACM0   # laser (Hokuyo)
  #     - /dev/video0:/dev/video0     # camera
  #   group_add:
  #     - dialout
  #     - video
  #   ports:
  #     - "127.0.0.1:8080:8080"

volumes:
  minder-data:
