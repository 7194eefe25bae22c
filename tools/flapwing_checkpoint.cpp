// flapwing-checkpoint: inspect and compare flapwing HDF5 checkpoints.
//   flapwing-checkpoint info FILE          step, time, zones and datasets
//   flapwing-checkpoint diff A B [--tol T] largest difference per dataset; exit 1 if any > T
#include <CLI/CLI.hpp>
#include <cmath>
#include <iomanip>
#include <iostream>

#include "io/checkpoint.hpp"
#include "mesh/error.hpp"

namespace {

using flapwing::io::Checkpoint;

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  if (a.size() != b.size()) return INFINITY;
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::isnan(a[i]) && std::isnan(b[i])) continue;  // e.g. "no relaxation yet": equal
    const double e = std::abs(a[i] - b[i]);
    if (!(e <= d)) d = std::isnan(e) ? INFINITY : e;
  }
  return d;
}

void info(const Checkpoint& c, const std::string& path) {
  std::cout << path << ": step " << c.step << ", time " << std::setprecision(17) << c.time << ", "
            << c.zone_names.size() << " zones\n";
  for (const auto& [name, zones] : c.zone_fields) {
    std::size_t n = 0;
    for (const auto& z : zones) n += z.size();
    std::cout << "  zone field " << name << ": " << n << " values\n";
  }
  for (const auto& [name, v] : c.global)
    std::cout << "  global " << name << ": " << v.size() << "\n";
  for (const auto& [name, v] : c.integers)
    std::cout << "  integers " << name << ": " << v.size() << "\n";
}

int diff(const Checkpoint& a, const Checkpoint& b, double tol) {
  int bad = 0;
  auto report = [&](const std::string& what, double d) {
    std::cout << "  " << std::left << std::setw(28) << what << " max |a - b| = " << d << "\n";
    if (!(d <= tol)) ++bad;
  };
  report("step", std::abs(double(a.step - b.step)));
  report("time", std::abs(a.time - b.time));
  if (a.zone_names != b.zone_names) {
    std::cout << "  zones differ\n";
    return 1;
  }
  for (const auto& [name, za] : a.zone_fields) {
    const auto it = b.zone_fields.find(name);
    if (it == b.zone_fields.end()) {
      std::cout << "  zone field " << name << " only in the first file\n";
      ++bad;
      continue;
    }
    double d = 0.0;
    for (std::size_t z = 0; z < za.size(); ++z) d = std::max(d, max_diff(za[z], it->second[z]));
    report("zone field " + name, d);
  }
  for (const auto& [name, va] : a.global) {
    const auto it = b.global.find(name);
    report("global " + name, it == b.global.end() ? INFINITY : max_diff(va, it->second));
  }
  return bad ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"flapwing-checkpoint: inspect and compare flapwing checkpoints"};
  app.require_subcommand(1);
  std::string file, a, b;
  double tol = 0.0;
  auto* i = app.add_subcommand("info", "print what a checkpoint holds");
  i->add_option("file", file)->required()->check(CLI::ExistingFile);
  auto* d = app.add_subcommand("diff", "compare two checkpoints value by value");
  d->add_option("a", a)->required()->check(CLI::ExistingFile);
  d->add_option("b", b)->required()->check(CLI::ExistingFile);
  d->add_option("--tol", tol, "largest accepted absolute difference")->capture_default_str();
  CLI11_PARSE(app, argc, argv);
  try {
    if (*i) {
      info(flapwing::io::read_checkpoint(file), file);
      return 0;
    }
    std::cout << std::setprecision(3) << a << " vs " << b << ":\n";
    const int rc = diff(flapwing::io::read_checkpoint(a), flapwing::io::read_checkpoint(b), tol);
    std::cout << (rc ? "DIFFERENT\n" : "IDENTICAL within tolerance\n");
    return rc;
  } catch (const flapwing::InputError& e) {
    std::cerr << "flapwing-checkpoint: error: " << e.what() << "\n";
    return 2;
  }
}
