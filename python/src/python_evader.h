// An evader strategy written in Python: an object with decide(view) that gets a
// hunt.EvaderView (world frame) and returns a hunt.EvaderDecision (target in the world frame).
// Its optional captured(view) is the capture test; without one, the papers' test (bcsla
// eq. 10: no feasible direction among the Q candidates), with the strategy's Q and L_safe
// parameters when it declares them, else Table I's (docs/decisions.md A15). extra_columns()
// and snapshot()/restore() (or a picklable object) as for teams.
#pragma once

#include <pybind11/pybind11.h>

#include <memory>
#include <string>
#include <vector>

#include "hunt/strategy.h"
#include "python/src/py_ref.h"

namespace hunt::python {

class PythonEvader final : public EvaderStrategy {
 public:
  // With the GIL held. `params`: the world's evader parameters (Q, L_safe for the default test).
  PythonEvader(pybind11::object strategy, std::string who, std::string state,
               pybind11::object world, const Params& params);
  EvaderDecision decide(const EvaderView& view, Rng& rng) override;
  bool captured(const EvaderView& view) const override;
  std::vector<std::string> extra_columns() const override { return extra_columns_; }
  std::unique_ptr<EvaderStrategy> clone() const override;

 private:
  PythonEvader(const PythonEvader& other, pybind11::object strategy);

  PyRef strategy_, world_;
  std::string who_, state_;
  std::vector<std::string> extra_columns_;
  bool own_test_ = false;  // it has captured(view)
  int q_ = 24;
  double l_safe_ = 0.39;
};

}  // namespace hunt::python
