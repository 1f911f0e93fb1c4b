// Reading back the VTK XML PolyData text that observe/vtk_series.hpp writes (ascii arrays).
#pragma once

#include <sstream>
#include <string>
#include <vector>

namespace millsim::test {

// The numbers of the DataArray whose tag holds `marker` (Name="..."), or of the first one
// inside the element `marker` (<Points>).
inline std::vector<double> data_array(const std::string& vtp, const std::string& marker) {
  size_t at = vtp.find(marker);
  if (at == std::string::npos) return {};
  if (marker.front() == '<') at = vtp.find("<DataArray", at); // an element: its first array
  const size_t begin = vtp.find('>', at) + 1;
  std::istringstream in(vtp.substr(begin, vtp.find("</DataArray>", begin) - begin));
  std::vector<double> out;
  for (double v; in >> v;)
    out.push_back(v);
  return out;
}

} // namespace millsim::test
