#include "output/power_csv.hpp"

#include "output/power_figures.hpp"

#include <stdexcept>

namespace millsim {

PowerCsv::PowerCsv(const std::filesystem::path& path, double mass_scale)
    : out_(path, std::ios::trunc), mass_scale_(mass_scale) {
  if (!out_) throw std::runtime_error("cannot write " + path.string());
  out_.precision(10);
  out_ << "revolution,measured,t_begin_s,t_end_s,mill_power_kw,mill_torque_power_kw,"
          "slice_dissipation_w,slice_torque_power_w";
  for (const char* c : pair_class_names)
    out_ << ',' << c << "_w";
  for (const char* m : dissipation_mode_names)
    out_ << ',' << m << "_w";
  out_ << ",max_overlap_ratio\n";
  out_.flush();
}

void PowerCsv::add(const RevolutionRecord& r) {
  const RevolutionPower p = revolution_power(r);
  out_ << r.index << ',' << (r.measured ? 1 : 0) << ',' << r.t_begin << ',' << r.t_end << ','
       << p.dissipation * mass_scale_ / 1000.0 << ',' << p.torque * mass_scale_ / 1000.0 << ','
       << p.dissipation << ',' << p.torque;
  for (const double w : p.by_class)
    out_ << ',' << w;
  for (const double w : p.by_mode)
    out_ << ',' << w;
  out_ << ',' << r.max_overlap_ratio << '\n';
  out_.flush();
}

} // namespace millsim
