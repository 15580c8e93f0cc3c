#pragma once
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <vector>

namespace quicksand::io {

/// One DataArray of a VTK XML file: its name, VTK type, components and raw little-endian bytes.
struct DataArray {
  std::string name;
  std::string type;  ///< Float64, Int32, Int64, UInt8
  int components = 1;
  std::vector<std::uint8_t> bytes;
};

/// A DataArray of doubles (components interleaved).
DataArray float64_array(const std::string& name, const std::vector<double>& values, int components = 1);
/// A DataArray of 64-bit integers.
DataArray int64_array(const std::string& name, const std::vector<std::int64_t>& values);

/// Writes `array` in VTK XML "binary" format: base64 of a UInt64 byte count followed by the data
/// (header and data encoded together, as VTK reads uncompressed inline data).
void write_data_array(std::ostream& out, const DataArray& array);

/// The cells of a PolyData piece: vertices (one per particle) or lines (one per contact), given
/// by VTK connectivity and offsets.
struct Cells {
  enum Kind { verts, lines } kind;
  std::vector<std::int64_t> connectivity, offsets;
};

/// Writes a VTK XML PolyData file (.vtp): `points` (x y z interleaved, m), the cells, point data
/// and cell data.
void write_polydata(std::ostream& out, const std::vector<double>& points, const Cells& cells,
                    const std::vector<DataArray>& point_data, const std::vector<DataArray>& cell_data);

/// Writes a VTK XML StructuredGrid file (.vts) of cells[0] x cells[1] x cells[2] cells:
/// `points` are the (cells + 1) corner points, x fastest, then y, then z (x y z interleaved, m).
void write_structured_grid(std::ostream& out, const std::size_t cells[3], const std::vector<double>& points,
                           const std::vector<DataArray>& cell_data);

/// The data sets of a ParaView collection (.pvd) with a time step below `before` (s), in order.
struct Collection {
  std::vector<double> times;
  std::vector<std::string> files;
};
Collection read_collection(const std::filesystem::path& file, double before);

/// A ParaView collection (.pvd) of `files` (relative paths) at `times` (s).
void write_collection(std::ostream& out, const std::vector<double>& times, const std::vector<std::string>& files);

}  // namespace quicksand::io
