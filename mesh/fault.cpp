#include "mesh/fault.hpp"

#include <cstdlib>
#include <map>

namespace flapwing {

namespace {

struct FaultSpec {
  bool set = false;
  std::string site, text;
  int rank = -1;
  long from = 1;
};

FaultSpec parse(const char* env) {
  FaultSpec f;
  if (!env || !*env) return f;
  std::string s = env;
  if (const auto h = s.find('#'); h != std::string::npos) {
    f.from = std::atol(s.c_str() + h + 1);
    s.resize(h);
  }
  if (const auto a = s.find('@'); a != std::string::npos) {
    f.rank = std::atoi(s.c_str() + a + 1);
    s.resize(a);
  }
  if (const auto c = s.find(':'); c != std::string::npos) {
    f.text = s.substr(c + 1);
    s.resize(c);
  }
  f.site = s;
  f.set = true;
  return f;
}

int launcher_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
    if (const char* v = std::getenv(name)) return std::atoi(v);
  return 0;
}

}  // namespace

bool fault_injected(const std::string& site, const std::string& what) {
  static const FaultSpec spec = parse(std::getenv("FLAPWING_FAULT"));
  static long calls = 0;
  if (!spec.set || spec.site != site) return false;
  if (spec.rank >= 0 && spec.rank != launcher_rank()) return false;
  if (what.find(spec.text) == std::string::npos) return false;
  return ++calls >= spec.from;
}

}  // namespace flapwing
