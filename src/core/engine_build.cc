#include "fedem_terramechanics/core/engine_build.h"

#include <dlfcn.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#ifndef FEDEM_ENGINE_LEVEL
#error "FEDEM_ENGINE_LEVEL names the x86-64 level this copy of the core library is built for"
#endif

namespace fedem_terramechanics {
namespace core {

const char* engineLevel() { return FEDEM_ENGINE_LEVEL; }

const char* enginePath() {
#if defined(__AVX512F__) && defined(__AVX512VL__)
  return FEDEM_ENGINE_LEVEL " (AVX-512)";
#elif defined(__AVX2__) && defined(__FMA__)
  return FEDEM_ENGINE_LEVEL " (AVX2 + FMA)";
#else
  return FEDEM_ENGINE_LEVEL " (scalar)";
#endif
}

namespace {

// FEDEM_ENGINE chooses the copy of the core library a program runs (engine_build.h). The loader has
// chosen before any code of the program runs, so a program whose loaded copy is not the one asked for
// is run again, at once, with the environment that makes the loader choose it: the folder of the
// AVX-512 copy first on LD_LIBRARY_PATH, or glibc's hwcaps tunable telling the loader to pass over the
// AVX2 folder. The process keeps its id, arguments and open files (a launcher that watches it, as
// roslaunch does, sees nothing). This runs as the library loads, before main.
constexpr const char* kVariable = "FEDEM_ENGINE";
constexpr const char* kRerun = "FEDEM_ENGINE_RERUN";  // the process id that was run again
constexpr const char* kV4Folder = "fedem_terramechanics_x86-64-v4";
constexpr const char* kV3Folder = "glibc-hwcaps/x86-64-v3";

[[noreturn]] void refuse(const std::string& why) {
  std::fprintf(stderr, "fedem_terramechanics: %s=%s: %s\n", kVariable, std::getenv(kVariable), why.c_str());
  std::fflush(stderr);
  std::_Exit(1);  // bad input: the exit code every program of the package gives it
}

bool endsWith(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// The instruction sets of each level that the compilers can ask the CPU about (and the system has
// enabled: the AVX state is saved on a switch).
bool cpuRuns(const std::string& level) {
  if (level == "x86-64") return true;
  const bool v3 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma") &&
                  __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2");
  if (level == "x86-64-v3") return v3;
  return v3 && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
         __builtin_cpu_supports("avx512cd") && __builtin_cpu_supports("avx512dq") &&
         __builtin_cpu_supports("avx512vl");
}

// The folder of the baseline copy: the loaded copy's folder, less its level's sub-folder.
std::string baselineFolder() {
  Dl_info info{};
  if (!dladdr(reinterpret_cast<void*>(&engineLevel), &info) || !info.dli_fname)
    refuse("cannot tell where the core library was loaded from");
  std::string dir = info.dli_fname;
  dir = dir.substr(0, dir.rfind('/'));
  for (const char* sub : {kV3Folder, kV4Folder}) {
    const std::string tail = std::string("/") + sub;
    if (endsWith(dir, tail)) return dir.substr(0, dir.size() - tail.size());
  }
  return dir;
}

// The environment variable `name`, a list split at `sep`, without the items `drop` names, with
// `first` before the rest when not empty.
std::string listWithout(const char* name, char sep, bool (*drop)(const std::string&),
                        const std::string& first) {
  const char* old = std::getenv(name);
  std::string out = first, rest = old ? old : "";
  for (std::size_t at = 0; at <= rest.size();) {
    const std::size_t end = std::min(rest.find(sep, at), rest.size());
    const std::string item = rest.substr(at, end - at);
    if (!item.empty() && !drop(item)) out += (out.empty() ? "" : std::string(1, sep)) + item;
    at = end + 1;
  }
  return out;
}

bool isV4Folder(const std::string& dir) { return endsWith(dir, kV4Folder); }
bool isHwcapsTunable(const std::string& t) { return t.rfind("glibc.cpu.hwcaps=", 0) == 0; }

// The environment that makes the loader choose `level`'s copy, `base` the baseline copy's folder.
void setLoaderEnvironment(const std::string& level, const std::string& base) {
  setenv("LD_LIBRARY_PATH",
         listWithout("LD_LIBRARY_PATH", ':', isV4Folder, level == "x86-64-v4" ? base + "/" + kV4Folder : "")
             .c_str(),
         1);
  setenv(
      "GLIBC_TUNABLES",
      listWithout("GLIBC_TUNABLES", ':', isHwcapsTunable, level == "x86-64" ? "glibc.cpu.hwcaps=-AVX2" : "")
          .c_str(),
      1);
}

void chooseEngine(int, char** argv, char**) {
  const char* asked = std::getenv(kVariable);
  if (!asked || !*asked || std::strcmp(asked, "auto") == 0) return;
  const std::string level = asked;
  if (level != "x86-64" && level != "x86-64-v3" && level != "x86-64-v4")
    refuse("not an engine build (auto, x86-64, x86-64-v3, x86-64-v4)");
  if (!cpuRuns(level)) refuse("this CPU cannot run it (its instructions are not all there)");
  if (level == FEDEM_ENGINE_LEVEL) return;
  const std::string pid = std::to_string(getpid());
  const char* rerun = std::getenv(kRerun);
  if (rerun && pid == rerun)
    refuse(std::string("run again for it, the loader still gave the ") + FEDEM_ENGINE_LEVEL + " copy");
  setLoaderEnvironment(level, baselineFolder());
  setenv(kRerun, pid.c_str(), 1);
  execv("/proc/self/exe", argv);
  refuse(std::string("cannot run the program again: ") + std::strerror(errno));
}

// glibc calls a library's constructors with the program's argc, argv and environment.
__attribute__((constructor)) void chooseEngineAtLoad(int argc, char** argv, char** envp) {
  chooseEngine(argc, argv, envp);
}

}  // namespace
}  // namespace core
}  // namespace fedem_terramechanics
