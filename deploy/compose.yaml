# dpcap with Docker Compose: one coordinator (HTTP API + SQLite + zenoh router) and N workers.
#
#   cd deploy
#   echo "DPCAP_TOKEN=$(openssl rand -hex 32)" > .env
#   docker compose up -d --build                  # 2 workers
#   DPCAP_WORKERS=8 docker compose up -d          # or: docker compose up -d --scale worker=8
#   curl -s http://127.0.0.1:8080/api/v1/workers
#
# With the separate zenohd router (profile "zenohd"): it connects to the server's zenoh port and
# the workers connect to it:
#   DPCAP_ROUTER=tcp/zenohd:7447 docker compose --profile zenohd up -d --build
#
# Workers on other hosts: publish the zenoh port (below) and run there
#   docker run -d --restart unless-stopped --stop-timeout 60 dpcap dpcap-worker --connect tcp/THIS_HOST:7447
# Plain zenoh TCP is unauthenticated: firewall it to the worker hosts (docs/operations.md).

x-dpcap-image: &dpcap-image
  image: dpcap:latest
  build:
    context: ..
    dockerfile: deploy/Dockerfile

services:
  server:
    <<: *dpcap-image
    command:
      - dpcap-server
      - --listen
      - 0.0.0.0:8080
      - --database
      - /var/lib/dpcap/dpcap.sqlite
      - --zenoh-listen
      - tcp/0.0.0.0:7447
      - --workers
      - "0"
    environment:
      # required: POST/PUT/DELETE need `Authorization: Bearer $DPCAP_TOKEN` (read by
      # dpcap-server from the environment, so it is not on the command line)
      DPCAP_TOKEN: ${DPCAP_TOKEN:?set DPCAP_TOKEN, e.g. in deploy/.env}
      RUST_LOG: ${RUST_LOG:-info}
    ports:
      # HTTP, published on the host's loopback by default; set DPCAP_HTTP_BIND=0.0.0.0 only
      # behind a TLS reverse proxy or on a trusted network
      - "${DPCAP_HTTP_BIND:-127.0.0.1}:8080:8080"
      # zenoh, for workers on other hosts (firewall it):
      # - "7447:7447"
    volumes:
      # the SQLite file and its -wal/-shm files
      - dpcap-data:/var/lib/dpcap
    healthcheck:
      test: ["CMD", "curl", "-fsS", "http://127.0.0.1:8080/healthz"]
      interval: 10s
      timeout: 3s
      retries: 3
    # SIGTERM is graceful; Compose's default 10 s would cut it short
    stop_grace_period: 60s
    restart: unless-stopped

  worker:
    <<: *dpcap-image
    command:
      - dpcap-worker
      - --connect
      - ${DPCAP_ROUTER:-tcp/server:7447}
      - --drain-s
      - "30"
    environment:
      RUST_LOG: ${RUST_LOG:-info}
    # ids default to each process's zenoh id: unique per replica
    deploy:
      replicas: ${DPCAP_WORKERS:-2}
    # not required (a worker waits for the router), only to start in a sensible order
    depends_on:
      - server
    stop_grace_period: 60s
    restart: unless-stopped

  zenohd:
    profiles: ["zenohd"]
    image: dpcap-zenohd:1.10.2
    build:
      context: ..
      dockerfile: deploy/Dockerfile
      target: zenohd
    # -e: this router connects to the server's router (both reconnect after a restart)
    command: ["-c", "/etc/dpcap/zenohd.json5", "-e", "tcp/server:7447"]
    volumes:
      - ./zenohd.json5:/etc/dpcap/zenohd.json5:ro
    # ports:
    #   - "7447:7447"    # for workers on other hosts (firewall it)
    restart: unless-stopped

volumes:
  dpcap-data:
