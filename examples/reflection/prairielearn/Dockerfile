# The image PrairieLearn's external grader runs tests/run.sh in (info.json's
# "image"): Debian with glsandbox built headless and installed. Build it from
# the top of the glsandbox tree:
#   docker build -f examples/reflection/prairielearn/Dockerfile -t glsandbox-grader .
FROM debian:bookworm-slim
ENV DEBIAN_FRONTEND=noninteractive
RUN apt-get update -qq && apt-get install -y -qq --no-install-recommends gcc make pkg-config && \
    rm -rf /var/lib/apt/lists/*
COPY . /opt/glsandbox
# The Makefile installs the rest of config.mk's BUILD_DEBS (OSMesa, Lua 5.4, libpng, dkjson ...).
RUN apt-get update -qq && make -C /opt/glsandbox build/glsandbox && make -C /opt/glsandbox install && \
    rm -rf /var/lib/apt/lists/* && glsandbox grade --help >/dev/null
# PrairieLearn mounts /grade; the grader runs as this user, never root.
RUN useradd --create-home grader
USER grader
