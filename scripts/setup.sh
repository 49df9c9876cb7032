#!/usr/bin/env bash
# Set up orca in ./.venv from the lock file: Python 3.12 venv, every locked package, orca itself (editable),
# and the assets the project builds from registry packages at install time.  Idempotent and quick when done.
#   scripts/setup.sh          runtime install
#   scripts/setup.sh --test   plus what the test suite needs (system packages for browser/video tests)
set -euo pipefail
cd "$(dirname "$0")/.."
VENV=.venv
want_test=0
[[ "${1:-}" == "--test" ]] && want_test=1

find_python() {
  for c in python3.12 "$(command -v pyenv >/dev/null 2>&1 && echo "$(pyenv root)/versions/3.12"*/bin/python3.12)" \
           /usr/bin/python3.12 /usr/local/bin/python3.12; do
    for p in $c; do
      if [[ -n "$p" ]] && "$p" -c 'import sys; assert sys.version_info[:2] == (3, 12)' >/dev/null 2>&1; then
        echo "$p"; return 0
      fi
    done
  done
  return 1
}

stamp="$VENV/.orca-installed"
hash=$(cat requirements.lock pyproject.toml plugins/*/pyproject.toml | sha256sum | cut -d' ' -f1)
if [[ ! -f "$stamp" || "$(cat "$stamp")" != "$hash" ]]; then
  if [[ ! -x "$VENV/bin/python" ]]; then
    PY=$(find_python) || { echo "setup: Python 3.12 not found (lerobot 0.5+ needs it): install it, e.g. 'pyenv install 3.12'" >&2; exit 1; }
    echo "setup: creating $VENV with $PY"
    "$PY" -m venv "$VENV"
  fi
  "$VENV/bin/python" -m pip install -q --disable-pip-version-check "uv==0.13.15"
  echo "setup: installing the locked dependency set (requirements.lock)"
  "$VENV/bin/uv" pip sync --python "$VENV/bin/python" requirements.lock
  "$VENV/bin/uv" pip install --python "$VENV/bin/python" --no-deps -e .
  # LeRobot plugins (LeRobot's CLIs find installed distributions named lerobot_robot_* etc.)
  for plugin in plugins/*/; do
    "$VENV/bin/uv" pip install --python "$VENV/bin/python" --no-deps -e "$plugin"
  done
  echo "$hash" > "$stamp"
fi

# Assets built from registry packages (idempotent; each step checks what it already has).
for step in scripts/assets.d/*.sh; do
  [[ -e "$step" ]] && VENV="$VENV" bash "$step"
done
if [[ $want_test == 1 ]]; then
  for step in scripts/test-deps.d/*.sh; do
    [[ -e "$step" ]] && VENV="$VENV" bash "$step"
  done
fi
echo "setup: ready ($("$VENV/bin/python" --version), $("$VENV/bin/orca" --help >/dev/null && echo 'orca CLI ok'))"
