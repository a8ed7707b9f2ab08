# Sourced: fedem_with_engine LIB LEVEL CMD... runs CMD on the engine built for the x86-64 LEVEL
# (x86-64, x86-64-v3, x86-64-v4), LIB the folder of libfedem_terramechanics_core.so (a workspace's
# devel/lib or install/lib); fedem_engine_levels prints the levels this CPU runs, as glibc's loader
# sees them. (docs/model.md, "One build of the engine per x86-64 level".)
fedem_with_engine() {
  local lib=$1 level=$2
  shift 2
  case $level in
    x86-64) GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX2 "$@" ;;
    x86-64-v3) GLIBC_TUNABLES=glibc.cpu.hwcaps=-AVX512F "$@" ;;
    x86-64-v4) LD_LIBRARY_PATH="$lib/fedem_terramechanics_x86-64-v4${LD_LIBRARY_PATH:+:$LD_LIBRARY_PATH}" "$@" ;;
    *) echo "fedem_with_engine: no engine build for '$level' (x86-64, x86-64-v3, x86-64-v4)" >&2; return 2 ;;
  esac
}
fedem_engine_levels() {
  local loader level
  loader=$("$(ldconfig -p | awk '/ld-linux-x86-64.so.2/ { print $NF; exit }')" --help)
  echo x86-64
  for level in x86-64-v3 x86-64-v4; do
    if grep -qF "$level (supported" <<< "$loader"; then echo "$level"; fi
  done
}
