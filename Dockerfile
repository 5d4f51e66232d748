# Multi-stage build: compile in the Rust image, run from a slim Debian as a non-root user.
FROM rust:1-bookworm AS build
WORKDIR /src
COPY Cargo.toml Cargo.lock ./
COPY src ./src
COPY crates ./crates
COPY migrations ./migrations
COPY benches ./benches
COPY examples ./examples
COPY openapi.yaml ./
COPY web ./web
RUN cargo build --release --locked --bin profeasm

FROM debian:bookworm-slim
# A fixed uid and gid, so `USER` can name them by number (hadolint DL3066: a name may not
# resolve on the host, e.g. for the owner of a bind-mounted /data).
RUN groupadd --system --gid 10001 profeasm \
    && useradd --system --uid 10001 --gid 10001 --home-dir /data --shell /usr/sbin/nologin profeasm \
    && mkdir -p /data && chown 10001:10001 /data
COPY --from=build /src/target/release/profeasm /usr/local/bin/profeasm
USER 10001:10001
VOLUME ["/data"]
ENV PROFEASM_ADDR=0.0.0.0:8080 PROFEASM_DB=/data/profeasm.db
EXPOSE 8080
HEALTHCHECK --interval=30s --timeout=5s --start-period=10s --retries=3 \
    CMD ["profeasm", "healthcheck", "--url", "http://127.0.0.1:8080/healthz"]
STOPSIGNAL SIGTERM
ENTRYPOINT ["profeasm"]
CMD ["serve"]
