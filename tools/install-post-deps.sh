#!/usr/bin/env bash
# Installs the optional post-processing packages of tools/packages-post.txt (ParaView, Xvfb)
# that are missing (as root, or via sudo): tools/install-deps.sh with that list.
set -euo pipefail
exec bash "$(cd "$(dirname "$0")" && pwd)/install-deps.sh" packages-post.txt
