#!/bin/sh
# Gradescope runs this once, as root, when it builds the autograder's image
# from this folder (unzipped into /autograder/source). It installs
# glsandbox's Debian/Ubuntu packages and builds the headless executable from
# the source bundled in glsandbox/ (links into the repository, which zip
# follows, so the zip holds real files).
#
# AUTOGRADER_SOURCE  where this folder is (default /autograder/source)
set -eu
SOURCE=${AUTOGRADER_SOURCE:-/autograder/source}
export DEBIAN_FRONTEND=noninteractive
apt-get update -qq
apt-get install -y -qq --no-install-recommends gcc make pkg-config
# The Makefile installs the rest of config.mk's BUILD_DEBS itself.
make -C "$SOURCE/glsandbox" build/glsandbox
"$SOURCE/glsandbox/build/glsandbox" grade --help >/dev/null
echo "glsandbox built: $SOURCE/glsandbox/build/glsandbox"
