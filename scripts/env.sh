# Source this file to get a working treward ROS shell:   source scripts/env.sh
# Puts Debian's /usr/bin first (a pyenv python3 may shadow the ROS modules) and sources the
# catkin workspace that scripts/setup builds.
_treward_root="$(cd "$(dirname "${BASH_SOURCE[0]:-$0}")/.." && pwd)"
export TREWARD_ROOT="${_treward_root}"
export TREWARD_WS="${TREWARD_WS:-${_treward_root}/.ws}"
export PATH="/usr/bin:/bin:${PATH}"
if [ -f "${TREWARD_WS}/devel/setup.bash" ]; then
  # ROS's setup scripts are not nounset-safe: relax -u while sourcing them.
  case $- in *u*) _treward_u=1; set +u ;; *) _treward_u=0 ;; esac
  # shellcheck disable=SC1091
  source "${TREWARD_WS}/devel/setup.bash"
  [ "${_treward_u}" = 1 ] && set -u
  unset _treward_u
  # The offline tool as a plain command: `treward learn ...` (same binary as `rosrun treward treward`,
  # without rosrun's search of the source tree).
  case ":${PATH}:" in *":${TREWARD_WS}/devel/lib/treward:"*) ;; *) export PATH="${PATH}:${TREWARD_WS}/devel/lib/treward" ;; esac
else
  echo "treward: no workspace at ${TREWARD_WS} yet; run ./scripts/setup first" >&2
fi
export ROS_HOME="${ROS_HOME:-${HOME:-/tmp}/.ros}"
unset _treward_root
