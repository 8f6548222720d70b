# A planning server and a one-shot client that plans the demo instance through it over DDS and
# writes plan.yaml and plan.svg into ./out. From the repository root:
#   docker compose -f docker/compose.yaml up --build --abort-on-container-exit --exit-code-from demo
# Both containers use the UDP-only profile: separate containers do not share /dev/shm, and Fast
# DDS's shared-memory transport would otherwise be tried first (see docker/README.md).
services:
  server:
    build:
      context: ..
      dockerfile: docker/Dockerfile
    image: cipher:latest
    command: ["--domain", "0", "--participant-profile", "cipher_participant_udp"]
    init: true
    restart: unless-stopped
    # Longer than the server's own stop (shutdown_grace_s + acknowledgements; its watchdog ends a
    # hung stop after shutdown_grace_s + 12.5 s), so `docker compose stop` never SIGKILLs it.
    stop_grace_period: 20s

  demo:
    image: cipher:latest
    depends_on:
      - server
    entrypoint: ["cipher"]
    command: ["plan", "/usr/share/cipher/demo_instance.yaml", "--domain", "0", "--udp",
              "--server-timeout", "30", "-o", "/work/out/plan.yaml", "--svg", "/work/out/plan.svg"]
    # Root only so the one-shot demo can write into the bind-mounted ./out whatever its owner.
    user: "0:0"
    volumes:
      - ./out:/work/out
    restart: "no"
