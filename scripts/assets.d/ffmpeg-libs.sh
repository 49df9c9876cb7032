#!/usr/bin/env bash
# System step: FFmpeg's shared libraries, which torchcodec (LeRobot's default video decoder) loads at run time.
# Without them every dataset load prints ~100 lines of torchcodec's loading traceback before falling back.
# torchcodec ships cores for FFmpeg 4-8; Debian 12 provides FFmpeg 5 (libavutil57), Debian 13 FFmpeg 7.
set -euo pipefail
if ldconfig -p 2>/dev/null | grep -qE 'libavutil\.so\.(56|57|58|59|60) '; then
  exit 0
fi
SUDO=""
[[ $(id -u) != 0 ]] && SUDO="sudo -n"
if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup: no FFmpeg shared libraries and no apt-get: install FFmpeg 4-8's libraries (libavutil etc.) or datasets decode with pyav and print torchcodec's traceback" >&2
  exit 0
fi
pkgs=$(apt-cache show libavutil59 >/dev/null 2>&1 \
  && echo "libavutil59 libavcodec61 libavformat61 libavdevice61 libavfilter10 libswscale8 libswresample5" \
  || echo "libavutil57 libavcodec59 libavformat59 libavdevice59 libavfilter8 libswscale6 libswresample4")
echo "setup: installing FFmpeg's shared libraries for torchcodec ($pkgs)"
$SUDO apt-get update -qq || true
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends $pkgs >/dev/null \
  || echo "setup: could not install FFmpeg's libraries ($pkgs): datasets will decode with pyav after torchcodec's traceback" >&2
