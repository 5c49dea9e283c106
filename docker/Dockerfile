# Seafast container image.
# Build from the repository root (the build context is the whole repo):
#   docker build -f docker/Dockerfile -t seafast .

# --- Build stage: compile the release binary with the locked dependency set. ---
FROM rust:1-slim-bookworm AS builder
WORKDIR /src
# .dockerignore keeps target/ and .git/ out of the context.
COPY . .
RUN cargo build --release --locked

# --- Runtime stage: slim Debian with only what the service needs. ---
FROM debian:bookworm-slim
# curl is only for the HEALTHCHECK below.
RUN apt-get update \
    && apt-get install -y --no-install-recommends curl \
    && rm -rf /var/lib/apt/lists/*
# Run as an unprivileged user with a fixed uid/gid.
RUN groupadd --system --gid 10001 seafast \
    && useradd --system --uid 10001 --gid seafast --no-create-home --shell /usr/sbin/nologin seafast
COPY --from=builder /src/target/release/seafast /usr/local/bin/seafast
# Numeric uid so orchestrators can verify "runAsNonRoot".
USER 10001:10001
# Listen on all interfaces inside the container.
ENV SEAFAST_LISTEN=0.0.0.0:8080
EXPOSE 8080
# Port 8080 is hard-coded here: change it too if SEAFAST_LISTEN is overridden.
HEALTHCHECK CMD curl -fsS http://127.0.0.1:8080/healthz || exit 1
ENTRYPOINT ["seafast"]
CMD ["serve"]
