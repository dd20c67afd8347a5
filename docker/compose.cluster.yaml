# A Dask cluster from the project's image: a scheduler, two workers, and a job run against them
# (`sensorsim run --cluster tcp://scheduler:8786`). Workers and the job share the volume mounted
# at /data, where the job's files and manifests go (a job's relative output paths are taken
# against the job's folder, /data, on every worker). The example job comes from the checkout.
#   docker compose -f docker/compose.cluster.yaml up -d --build scheduler worker-1 worker-2
#   docker compose -f docker/compose.cluster.yaml run --rm job      # again: every frame is kept
#   docker compose -f docker/compose.cluster.yaml down -v
# (docker/smoke.sh runs this file with podman-compose in CI, with host networking on free loopback
#  ports instead of the compose network; see docker/compose.yaml.)
x-sensorsim: &sensorsim
  image: sensorsim:latest
  volumes:
    - sensorsim-jobs:/data

services:
  scheduler:
    <<: *sensorsim
    build:
      context: ..
      dockerfile: docker/Dockerfile
    entrypoint: ["dask"]
    command: ["scheduler", "--port", "8786", "--dashboard-address", ":8787"]
    ports:
      - "127.0.0.1:8786:8786"
      - "127.0.0.1:8787:8787"
  worker-1: &worker
    <<: *sensorsim
    entrypoint: ["dask"]
    # one task at a time: a frame casts on all the worker's cores itself
    command: ["worker", "tcp://scheduler:8786", "--nthreads", "1", "--name", "worker-1"]
    depends_on: [scheduler]
  worker-2:
    <<: *worker
    command: ["worker", "tcp://scheduler:8786", "--nthreads", "1", "--name", "worker-2"]
  job:
    <<: *sensorsim
    volumes:
      - sensorsim-jobs:/data
      - ../configs/jobs:/jobs:ro
    command: ["run", "/jobs/street_demo.yaml", "--cluster", "tcp://scheduler:8786"]
    depends_on: [worker-1, worker-2]

volumes:
  sensorsim-jobs:
