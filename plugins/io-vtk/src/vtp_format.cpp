#include "vtp_format.hpp"

#include <algorithm>

#include <fmt/format.h>

#include <cstdlib>
#include <cstring>
#include <fstream>

#include "base64.hpp"

namespace quicksand::io {

namespace {
template <class T>
std::vector<std::uint8_t> raw(const std::vector<T>& values) {
  std::vector<std::uint8_t> bytes(values.size() * sizeof(T));
  if (!values.empty()) std::memcpy(bytes.data(), values.data(), bytes.size());
  return bytes;
}
}  // namespace

DataArray float64_array(const std::string& name, const std::vector<double>& values, int components) {
  return {name, "Float64", components, raw(values)};
}

DataArray int64_array(const std::string& name, const std::vector<std::int64_t>& values) {
  return {name, "Int64", 1, raw(values)};
}

void write_data_array(std::ostream& out, const DataArray& array) {
  std::vector<std::uint8_t> block(sizeof(std::uint64_t) + array.bytes.size());
  const std::uint64_t size = array.bytes.size();
  std::memcpy(block.data(), &size, sizeof size);
  if (size) std::memcpy(block.data() + sizeof size, array.bytes.data(), array.bytes.size());
  out << fmt::format("<DataArray type=\"{}\" Name=\"{}\" NumberOfComponents=\"{}\" format=\"binary\">\n", array.type,
                     array.name, array.components)
      << base64(block.data(), block.size()) << "\n</DataArray>\n";
}

void write_polydata(std::ostream& out, const std::vector<double>& points, const Cells& cells,
                    const std::vector<DataArray>& point_data, const std::vector<DataArray>& cell_data) {
  const bool verts = cells.kind == Cells::verts;
  const char* section = verts ? "Verts" : "Lines";
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
         "<PolyData>\n"
      << fmt::format("<Piece NumberOfPoints=\"{}\" NumberOfVerts=\"{}\" NumberOfLines=\"{}\" NumberOfStrips=\"0\" "
                     "NumberOfPolys=\"0\">\n",
                     points.size() / 3, verts ? cells.offsets.size() : 0, verts ? 0 : cells.offsets.size());
  out << "<Points>\n";
  write_data_array(out, float64_array("Points", points, 3));
  out << "</Points>\n<PointData>\n";
  for (const auto& a : point_data) write_data_array(out, a);
  out << "</PointData>\n<CellData>\n";
  for (const auto& a : cell_data) write_data_array(out, a);
  out << "</CellData>\n<" << section << ">\n";
  write_data_array(out, int64_array("connectivity", cells.connectivity));
  write_data_array(out, int64_array("offsets", cells.offsets));
  out << "</" << section << ">\n</Piece>\n</PolyData>\n</VTKFile>\n";
}

void write_structured_grid(std::ostream& out, const std::size_t cells[3], const std::vector<double>& points,
                           const std::vector<DataArray>& cell_data) {
  const std::string extent = fmt::format("0 {} 0 {} 0 {}", cells[0], cells[1], cells[2]);
  out << "<?xml version=\"1.0\"?>\n"
         "<VTKFile type=\"StructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" header_type=\"UInt64\">\n"
      << fmt::format("<StructuredGrid WholeExtent=\"{}\">\n<Piece Extent=\"{}\">\n", extent, extent);
  out << "<Points>\n";
  write_data_array(out, float64_array("Points", points, 3));
  out << "</Points>\n<CellData>\n";
  for (const auto& a : cell_data) write_data_array(out, a);
  out << "</CellData>\n</Piece>\n</StructuredGrid>\n</VTKFile>\n";
}

Collection read_collection(const std::filesystem::path& file, double before) {
  Collection c;
  std::ifstream in(file);
  const std::string stamp = "<DataSet timestep=\"", name = "file=\"";
  for (std::string line; std::getline(in, line);) {
    const auto t = line.find(stamp), f = line.find(name);
    if (t == std::string::npos || f == std::string::npos) continue;
    const double time = std::strtod(line.c_str() + t + stamp.size(), nullptr);
    if (!(time < before)) break;
    const auto start = f + name.size();
    c.times.push_back(time);
    c.files.push_back(line.substr(start, line.find('"', start) - start));
  }
  return c;
}

void write_collection(std::ostream& out, const std::vector<double>& times, const std::vector<std::string>& files) {
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n";
  // In time order: a pre-failure snapshot (failure_snapshots) is written after later ones.
  std::vector<std::size_t> order(files.size());
  for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return times[a] < times[b]; });
  for (const std::size_t k : order)
    out << fmt::format("<DataSet timestep=\"{:.9e}\" part=\"0\" file=\"{}\"/>\n", times[k], files[k]);
  out << "</Collection>\n</VTKFile>\n";
}

}  // namespace quicksand::io
