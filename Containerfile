# stplan in a container image: Debian 12, the packages of
# scripts/install-deps.sh (the Slurm test's left out), a Release build
# installed under /usr/local (stplan on PATH). The image of the Kubernetes
# example in docs/cluster.md:
#
#   podman build -t registry.example.com/stplan:0.1.0 -f Containerfile .
FROM debian:12
COPY . /src/stplan
WORKDIR /src/stplan
RUN STPLAN_SKIP_SLURM=1 bash scripts/install-deps.sh \
 && cmake -S . -B /tmp/build -DCMAKE_BUILD_TYPE=Release -DSTPLAN_BUILD_TESTS=OFF -DSTPLAN_BUILD_BENCH=OFF \
 && cmake --build /tmp/build -j"$(nproc)" \
 && cmake --install /tmp/build \
 && rm -rf /tmp/build /var/lib/apt/lists/*
WORKDIR /work
CMD ["stplan", "--help"]
