#include "coupling/accelerator.hpp"

#include <sstream>

#include "coupling/flat_state.hpp"
#include "coupling/iqn_ils.hpp"
#include "coupling/relaxation.hpp"
#include "mesh/error.hpp"

namespace flapwing::coupling {

namespace {
std::string str(double v) {
  std::ostringstream s;
  s.precision(17);
  s << v;
  return s.str();
}
}  // namespace

void Accelerator::check_size(const Eigen::VectorXd& x, const Eigen::VectorXd& xt) {
  FLAPWING_ASSERT(x.size() == xt.size());
  if (size_ < 0) size_ = x.size();
  FLAPWING_ASSERT(x.size() == size_);
}

std::vector<double> Accelerator::save() const {
  detail::FlatWriter w;
  w.put(tag_);
  w.put(static_cast<double>(size_ + 1));  // 0: no update yet
  w.put(last_);
  save_state(w);
  return w.take();
}

void Accelerator::restore(const std::vector<double>& data) {
  detail::FlatReader r(data, tag_, name_);
  size_ = r.get_count() - 1;
  last_ = r.get();
  restore_state(r);
  r.finish();
}

std::unique_ptr<Accelerator> make_accelerator(const AcceleratorOptions& o) {
  // Written so that NaN fails every check.
  if (!(o.relaxation > 0.0 && o.relaxation <= 2.0))
    throw InputError("coupling.relaxation = " + str(o.relaxation) + ": must be in (0, 2]");
  if (!(o.max_relaxation > 0.0))
    throw InputError("coupling.max_relaxation = " + str(o.max_relaxation) + ": must be > 0");
  if (o.reuse < 0)
    throw InputError("coupling.reuse = " + std::to_string(o.reuse) + ": must be >= 0");
  if (!(o.filter >= 0.0)) throw InputError("coupling.filter = " + str(o.filter) + ": must be >= 0");

  if (o.method == "constant") return std::make_unique<ConstantRelaxation>(o.relaxation);
  if (o.method == "aitken") return std::make_unique<Aitken>(o.relaxation, o.max_relaxation);
  if (o.method == "iqn-ils") return std::make_unique<IqnIls>(o.relaxation, o.reuse, o.filter);
  throw InputError("coupling.accelerator = '" + o.method +
                   "': unknown method (expected constant, aitken or iqn-ils)");
}

}  // namespace flapwing::coupling
