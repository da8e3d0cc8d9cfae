# Build: the release binary from the locked dependency set, stripped.
FROM rust:1.95-slim-bookworm AS build
WORKDIR /src
ENV CARGO_PROFILE_RELEASE_DEBUG=0 CARGO_PROFILE_RELEASE_STRIP=symbols
# The dependencies first, in a layer of their own, against stand-in sources: a change of
# raytree's own code does not build them again. (The manifest names two test targets, so
# they get stand-ins too; the tests are not part of the image.)
COPY Cargo.toml Cargo.lock ./
RUN mkdir -p src tests/api tests/differential \
    && echo 'fn main() {}' > src/main.rs && touch src/lib.rs \
    && touch tests/api/main.rs tests/differential/main.rs \
    && cargo build --release --locked --bin raytree \
    && rm -rf src
COPY src ./src
COPY api ./api
COPY scenes ./scenes
# The sources may be older than the stand-ins' build: touched so cargo sees them as new.
RUN touch src/main.rs src/lib.rs && cargo build --release --locked --bin raytree

# Run: a slim image with the binary, the example scenes and a non-root user.
FROM debian:bookworm-slim
RUN apt-get update && apt-get install -y --no-install-recommends curl ca-certificates \
    && rm -rf /var/lib/apt/lists/* \
    && useradd --system --uid 10001 --home /app raytree
WORKDIR /app
COPY --from=build /src/target/release/raytree /usr/local/bin/raytree
COPY scenes ./scenes
USER raytree
ENV RAYTREE_ADDR=0.0.0.0:8080
EXPOSE 8080
HEALTHCHECK --interval=10s --timeout=3s --start-period=5s --retries=3 \
    CMD curl -fsS http://127.0.0.1:8080/healthz || exit 1
ENTRYPOINT ["raytree"]
CMD ["serve"]
