#pragma once
// Fault injection for the fault tests (tests/fault): the environment variable
//   FLAPWING_FAULT=<site>[:<text>][@<rank>][#<n>]
// makes fault_injected(site, what) true on rank <rank> (any rank if absent; the rank as the MPI
// launcher tells it) when `what` contains <text>, from the n-th such call on (default 1). The
// callers then fail as a real fault would (a full disk, an unreadable file). Unset: false, at
// the cost of one cached lookup.
#include <string>

namespace flapwing {

bool fault_injected(const std::string& site, const std::string& what = "");

}  // namespace flapwing
