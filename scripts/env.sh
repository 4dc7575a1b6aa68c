# Puts a build tree's `hunt` on PATH and its Python module on PYTHONPATH, for this shell:
#
#   . scripts/env.sh              # <repo>/build/release
#   . scripts/env.sh build/debug  # another build directory (relative to the current one)
#
# Source it (bash or zsh); running it as a program changes nothing. An installed hunt
# (`cmake --install build/release --prefix PREFIX`, docs/library.md) needs only PREFIX/bin on PATH.
hunt_env_repo="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")/.." && pwd)"
hunt_env_build="${1:-$hunt_env_repo/build/release}"
if [ ! -x "$hunt_env_build/hunt" ]; then
  echo "env.sh: no hunt in $hunt_env_build (build it first: scripts/build.sh release)" >&2
  unset hunt_env_repo hunt_env_build
  return 2 2>/dev/null || exit 2
fi
hunt_env_build="$(cd "$hunt_env_build" && pwd)"
case ":$PATH:" in
  *":$hunt_env_build:"*) ;;
  *) PATH="$hunt_env_build:$PATH" ;;
esac
case ":${PYTHONPATH:-}:" in
  *":$hunt_env_build/python:"*) ;;
  *) PYTHONPATH="$hunt_env_build/python${PYTHONPATH:+:$PYTHONPATH}" ;;
esac
export PATH PYTHONPATH
unset hunt_env_repo hunt_env_build
