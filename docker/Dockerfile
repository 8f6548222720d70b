# Cipher planning service: build stage with the project's own bootstrap script (the same steps CI
# runs), then a small Debian 12 runtime image with the two executables and the configuration.
#   docker build -f docker/Dockerfile -t cipher .        (from the repository root)
#   docker compose -f docker/compose.yaml up --build --abort-on-container-exit --exit-code-from demo
#       (server + one-shot demo client; without the two flags the server keeps running after it)

# The base images are build arguments: scripts/container_check.sh builds on a Debian 12 base made
# by mmdebstrap from the Debian packages alone (no registry), e.g.
#   podman build --isolation chroot --build-arg BASE=localhost/debian:bookworm \
#       --build-arg RUNTIME_BASE=localhost/debian:bookworm -f docker/Dockerfile -t cipher .
ARG BASE=debian:12
ARG RUNTIME_BASE=debian:12-slim

FROM ${BASE} AS build
ENV DEBIAN_FRONTEND=noninteractive
WORKDIR /src
# Packages first, so the (slow) apt layer is cached across source changes.
COPY scripts/bootstrap.sh scripts/bootstrap.sh
RUN bash scripts/bootstrap.sh && rm -rf /var/lib/apt/lists/*
# docker/Dockerfile.dockerignore keeps host build trees (their CMakeCache.txt names host paths),
# scratch files and .git out of the context; the image builds in /build, outside the sources.
COPY . .
RUN cmake -S . -B /build -DCMAKE_BUILD_TYPE=Release -DCIPHER_BUILD_TESTS=OFF \
 && cmake --build /build -j"$(nproc)" --target cipher cipher-server \
 && strip /build/bin/cipher /build/bin/cipher-server

FROM ${RUNTIME_BASE} AS runtime
# ARG, not ENV: only for the apt step, not in the environment of every container of the image.
ARG DEBIAN_FRONTEND=noninteractive
# Exactly the shared libraries the two executables link (ldd on the build stage's output).
RUN apt-get update -qq \
 && apt-get install -y -qq --no-install-recommends \
      libfastrtps2.9 libfastcdr1 libfoonathan-memory0.7.2 libtinyxml2-9 libssl3 \
      libompl16 libode8 libccd2 libboost-serialization1.74.0 libboost-filesystem1.74.0 \
      libyaml-cpp0.7 libspdlog1.10 libfmt9 libsqlite3-0 \
 && rm -rf /var/lib/apt/lists/* \
 && useradd --system --uid 10001 cipher
COPY --from=build /build/bin/cipher /build/bin/cipher-server /usr/local/bin/
COPY config/ /etc/cipher/
COPY docker/demo_instance.yaml /usr/share/cipher/demo_instance.yaml
USER cipher
WORKDIR /work
# The client finds the same profiles; the UDP-only profile is selected per container (below).
ENV CIPHER_DDS_PROFILES=/etc/cipher/dds/profiles.xml
# SIGTERM (docker stop) = graceful shutdown, exit 0 (exit 4 if the stop hangs: the server's
# watchdog). docker stop's default 10 s grace is shorter than that watchdog: use `-t 20`.
STOPSIGNAL SIGTERM
ENTRYPOINT ["cipher-server", "--config", "/etc/cipher/server.yaml"]
