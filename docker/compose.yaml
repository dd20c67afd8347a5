# sensorsim with its scenes on a named volume and the API key on.
#   SENSORSIM_API_KEY=$(openssl rand -hex 24) docker compose -f docker/compose.yaml up -d --build
#   curl -H "X-API-Key: $SENSORSIM_API_KEY" http://127.0.0.1:8000/v1/sensors
# (On machines where port mapping is not allowed, e.g. podman-compose on CI hosts, use
#  `network_mode: host` instead of `ports:` and set SENSORSIM_HOST=127.0.0.1: docker/smoke.sh
#  runs this file that way in CI, and checks the key and that scenes outlive `down` and `up`.)
services:
  sensorsim:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: sensorsim:latest
    environment:
      SENSORSIM_API_KEY: ${SENSORSIM_API_KEY:?set SENSORSIM_API_KEY to the key clients must send}
      SENSORSIM_WORKERS: "2"
      SENSORSIM_MAX_UPLOAD_BYTES: "268435456"
      SENSORSIM_SCENE_CACHE_SIZE: "8"
    ports:
      - "127.0.0.1:8000:8000"
    volumes:
      - sensorsim-data:/data
    restart: unless-stopped

volumes:
  sensorsim-data:
