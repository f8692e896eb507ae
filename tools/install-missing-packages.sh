# Sourced by tools/install-deps.sh and tools/install-cross-deps.sh (run as root).
# install_missing_packages WHAT PACKAGE...: apt-get installs those of the Debian packages that are
# not installed yet; WHAT names the set in the message when nothing is missing.
install_missing_packages() {
  local what=$1
  shift
  local missing=() p
  for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if ((${#missing[@]})); then
    echo "gazelight: installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    apt-get update -qq
    apt-get install -y -qq --no-install-recommends "${missing[@]}"
  else
    echo "gazelight: all $what are installed"
  fi
}
