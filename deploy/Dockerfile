# syntax=docker/dockerfile:1
# dpcap-server, dpcap-worker and the dpcap command line in one image (the default, last stage), and an optional zenohd
# image (target "zenohd"). Build from the repository root:
#   docker build -f deploy/Dockerfile -t dpcap .
#   docker build -f deploy/Dockerfile --target zenohd -t dpcap-zenohd .
# deploy/Dockerfile.dockerignore keeps target/ and .git out of the build context (BuildKit).
#
# The builder is bookworm, like the runtime: a binary linked against a newer glibc (rust:1.94
# without a suffix may be a newer Debian) would not start on bookworm-slim.

FROM rust:1.94-bookworm AS builder
WORKDIR /src
COPY . .
RUN --mount=type=cache,target=/usr/local/cargo/registry \
    --mount=type=cache,target=/src/target \
    cargo build --release --locked -p dpcap-server -p dpcap-worker -p dpcap-cli \
    && install -D -m 0755 target/release/dpcap-server target/release/dpcap-worker target/release/dpcap -t /out/

# Optional zenohd router (compose profile "zenohd"), built from crates.io, version pinned.
FROM rust:1.94-bookworm AS zenohd-builder
ARG ZENOHD_VERSION=1.10.2
RUN --mount=type=cache,target=/usr/local/cargo/registry \
    cargo install zenohd --locked --version "${ZENOHD_VERSION}" --root /out

FROM debian:bookworm-slim AS zenohd
RUN useradd --system --uid 10001 --home-dir /nonexistent --shell /usr/sbin/nologin zenohd
COPY --from=zenohd-builder /out/bin/zenohd /usr/local/bin/zenohd
USER zenohd
EXPOSE 7447/tcp
ENV RUST_LOG=info NO_COLOR=1
ENTRYPOINT ["/usr/local/bin/zenohd"]
CMD ["-c", "/etc/dpcap/zenohd.json5"]

FROM debian:bookworm-slim AS runtime
# sqlite3 for online backups (`sqlite3 /var/lib/dpcap/dpcap.sqlite ".backup ..."`), curl for the
# health check; the binaries themselves need only glibc (SQLite is compiled in).
RUN apt-get update \
    && apt-get install -y --no-install-recommends sqlite3 curl ca-certificates \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --uid 10001 --home-dir /var/lib/dpcap --shell /usr/sbin/nologin dpcap \
    && install -d -o dpcap -g dpcap -m 0750 /var/lib/dpcap
COPY --from=builder /out/ /usr/local/bin/
USER dpcap
WORKDIR /var/lib/dpcap
VOLUME ["/var/lib/dpcap"]
EXPOSE 8080/tcp 7447/tcp
ENV RUST_LOG=info NO_COLOR=1
# docker stop sends SIGTERM (graceful: running cases finish or are handed back); give it
# `--stop-timeout 60` / compose stop_grace_period, more than the 30 s drain.
STOPSIGNAL SIGTERM
CMD ["dpcap-server", "--listen", "0.0.0.0:8080", "--database", "/var/lib/dpcap/dpcap.sqlite", "--zenoh-listen", "tcp/0.0.0.0:7447"]
