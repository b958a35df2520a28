# Source me: one environment for tests, demo and users (venv, built workspace, local-only DDS).
_UG_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
# shellcheck disable=SC1091
source "$_UG_ROOT/.venv/bin/activate"
# shellcheck disable=SC1091
[ -f "$_UG_ROOT/install/setup.bash" ] && source "$_UG_ROOT/install/setup.bash"
# install/setup.bash does not add the venv's own prefix, where the ROS wheels keep their ament index.
case ":${AMENT_PREFIX_PATH:-}:" in *":$VIRTUAL_ENV:"*) ;; *) export AMENT_PREFIX_PATH="${AMENT_PREFIX_PATH:+$AMENT_PREFIX_PATH:}$VIRTUAL_ENV";; esac
export RMW_IMPLEMENTATION="${RMW_IMPLEMENTATION:-rmw_fastrtps_cpp}"
export ROS_AUTOMATIC_DISCOVERY_RANGE=LOCALHOST
export FASTRTPS_DEFAULT_PROFILES_FILE="$_UG_ROOT/config/fastdds_localhost.xml"
export FASTDDS_DEFAULT_PROFILES_FILE="$FASTRTPS_DEFAULT_PROFILES_FILE"
export ROS_DOMAIN_ID="${ROS_DOMAIN_ID:-$(( (RANDOM % 100) + 100 ))}"
export UNIMORPH_SHARED_DIR="${UNIMORPH_SHARED_DIR:-$_UG_ROOT/../shared}"
unset _UG_ROOT
