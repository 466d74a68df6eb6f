#include "crossval/output/sweep_vts.hpp"

#include <sstream>

#include "crossval/output/format.hpp"
#include "crossval/output/sweep_maps.hpp"

namespace stiffx::crossval {

namespace {

// A model's name as a std::string (to_string gives a C string), for concatenation.
std::string mname(ModelKind m) {
  return to_string(m);
}

}  // namespace

std::string sweep_vts(const SweepRun& r) {
  const SweepSpec& s = *r.spec;
  const int n0 = static_cast<int>(s.axes[0].values.size());
  const int n1 = s.axes.size() > 1 ? static_cast<int>(s.axes[1].values.size()) : 1;
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<VTKFile type=\"StructuredGrid\" version=\"0.1\" "
        "byte_order=\"LittleEndian\">\n<StructuredGrid WholeExtent=\"0 "
     << n0 - 1 << " 0 " << n1 - 1 << " 0 0\">\n<Piece Extent=\"0 " << n0 - 1 << " 0 " << n1 - 1
     << " 0 0\">\n<PointData>\n";
  // VTK orders points with the first index fastest; the sweep's points are row-major with the
  // second axis fastest: point (i, j) of VTK is sweep point i·n1 + j.
  auto write_array = [&](const std::string& name, const std::vector<double>& v) {
    os << "<DataArray type=\"Float64\" Name=\"" << name << "\" format=\"ascii\">\n";
    for (int j = 0; j < n1; ++j)
      for (int i = 0; i < n0; ++i) os << exact_text(v[static_cast<std::size_t>(i * n1 + j)]) << " ";
    os << "\n</DataArray>\n";
  };
  const auto models = requested_models(r);
  for (ModelKind m : models)
    for (std::size_t c = 0; c < sweep_columns().size(); ++c)
      write_array(mname(m) + "_" + sweep_columns()[c].name, column_map(r, m, c));
  for (const auto& [m, ref] : deviation_pairs(r))
    for (const char* cname : {"K11", "K22", "K33", "K44", "K55", "K66", "eig_min", "eig_max"}) {
      const std::size_t c = column_index(cname);
      write_array("dev_" + mname(m) + "_vs_" + mname(ref) + "_" + cname,
                  deviation_map(column_map(r, m, c), column_map(r, ref, c)));
    }
  os << "</PointData>\n<Points>\n<DataArray type=\"Float64\" NumberOfComponents=\"3\" "
        "format=\"ascii\">\n";
  for (int j = 0; j < n1; ++j)
    for (int i = 0; i < n0; ++i)
      os << exact_text(s.axes[0].shown[static_cast<std::size_t>(i)]) << " "
         << (s.axes.size() > 1 ? exact_text(s.axes[1].shown[static_cast<std::size_t>(j)]) : "0")
         << " 0\n";
  os << "</DataArray>\n</Points>\n</Piece>\n</StructuredGrid>\n</VTKFile>\n";
  return os.str();
}

}  // namespace stiffx::crossval
