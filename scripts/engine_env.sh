# Sourced: fedem_engine_levels prints the x86-64 levels of the engine's builds this CPU runs, as
# glibc's loader sees them. Any program of the package runs the build FEDEM_ENGINE names
# (docs/model.md, "One build of the engine per x86-64 level"):  FEDEM_ENGINE=x86-64-v4 CMD ...
fedem_engine_levels() {
  local loader level
  loader=$("$(ldconfig -p | awk '/ld-linux-x86-64.so.2/ { print $NF; exit }')" --help)
  echo x86-64
  for level in x86-64-v3 x86-64-v4; do
    if grep -qF "$level (supported" <<< "$loader"; then echo "$level"; fi
  done
}
