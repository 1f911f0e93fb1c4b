#include "output/power_csv.hpp"

#include "io/atomic_file.hpp"
#include "output/power_figures.hpp"
#include "setup/mill_setup.hpp"

#include <sstream>

namespace millsim {

PowerCsv::PowerCsv(std::filesystem::path path, double mass_scale)
    : path_(std::move(path)), mass_scale_(mass_scale) {
  std::ostringstream header;
  header << "revolution,measured,t_begin_s,t_end_s,mill_power_kw,mill_torque_power_kw,"
            "slice_dissipation_w,slice_torque_power_w";
  for (const char* c : pair_class_names) header << ',' << c << "_w";
  for (const char* m : dissipation_mode_names) header << ',' << m << "_w";
  header << ",max_overlap_ratio\n";
  text_ = header.str();
  write_file_atomically(path_, text_);
}

void PowerCsv::add(const RevolutionRecord& r) {
  const RevolutionPower p = revolution_power(r);
  std::ostringstream row;
  row.precision(10);
  const double kw = mill_kw_per_slice_w(mass_scale_);
  row << r.index << ',' << (r.measured ? 1 : 0) << ',' << r.t_begin << ',' << r.t_end << ','
      << p.dissipation * kw << ',' << p.torque * kw << ','
      << p.dissipation << ',' << p.torque;
  for (const double w : p.by_class) row << ',' << w;
  for (const double w : p.by_mode) row << ',' << w;
  row << ',' << r.max_overlap_ratio << '\n';
  text_ += row.str();
  write_file_atomically(path_, text_);
}

} // namespace millsim
