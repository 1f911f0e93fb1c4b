// power.csv: one row per revolution, written and flushed as each revolution ends so that
// an interrupted run keeps what it computed.
#pragma once

#include "core/mill_run.hpp"

#include <filesystem>
#include <fstream>

namespace millsim {

class PowerCsv {
public:
  // `mass_scale` converts slice power to the whole mill's.
  PowerCsv(const std::filesystem::path& path, double mass_scale);
  void add(const RevolutionRecord& revolution);

private:
  std::ofstream out_;
  double mass_scale_;
};

} // namespace millsim
