#pragma once
// Internal: packing accelerator state into the flat double vector of a checkpoint and back.
// Integers (sizes, flags) are stored as doubles, exact up to 2^53. Doubles are copied, so a
// restored state is bit for bit the saved one.
#include <Eigen/Dense>
#include <cmath>
#include <cstddef>
#include <string>
#include <vector>

#include "mesh/error.hpp"

namespace flapwing::coupling::detail {

class FlatWriter {
 public:
  void put(double v) { data_.push_back(v); }
  void put_vector(const Eigen::VectorXd& v) {
    put(static_cast<double>(v.size()));
    for (Eigen::Index i = 0; i < v.size(); ++i) data_.push_back(v[i]);
  }
  std::vector<double> take() { return std::move(data_); }

 private:
  std::vector<double> data_;
};

class FlatReader {
 public:
  // `tag` identifies the method that wrote the data (its first value).
  FlatReader(const std::vector<double>& data, double tag, const std::string& method)
      : data_(data), method_(method) {
    if (data_.empty() || data_[0] != tag)
      fail(
          "the checkpoint holds the state of another method (was coupling.accelerator "
          "changed?)");
    pos_ = 1;
  }
  double get() {
    if (pos_ >= data_.size()) fail("the checkpoint state is truncated");
    return data_[pos_++];
  }
  long get_count() {
    const double v = get();
    if (!(v >= 0.0) || v != std::floor(v) || v > 1e15) fail("the checkpoint state is corrupt");
    return static_cast<long>(v);
  }
  Eigen::VectorXd get_vector() {
    const long n = get_count();
    if (static_cast<std::size_t>(n) > data_.size() - pos_)
      fail("the checkpoint state is truncated");
    Eigen::VectorXd v(n);
    for (long i = 0; i < n; ++i) v[i] = data_[pos_++];
    return v;
  }
  void finish() {
    if (pos_ != data_.size()) fail("the checkpoint state has trailing data");
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("coupling.accelerator = '" + method_ + "': " + what);
  }
  const std::vector<double>& data_;
  std::string method_;
  std::size_t pos_ = 0;
};

}  // namespace flapwing::coupling::detail
