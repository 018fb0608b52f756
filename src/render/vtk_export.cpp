#include "render/vtk_export.hpp"

#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <stdexcept>

namespace crater {
namespace {

// Writes through a temp file beside the target and renames it: a reader (ParaView polling a
// running sweep) never opens half a file.
template <typename Write>
void writeAtomically(const std::filesystem::path& path, Write write) {
  std::filesystem::path temp = path;
  temp += ".tmp" + std::to_string(::getpid());
  {
    std::ofstream out(temp);
    if (!out) throw std::runtime_error("cannot create " + temp.string());
    out.precision(9);  // float data exactly, positions to 1 nm in a metre-sized box
    write(out);
    out.flush();
    if (!out) {
      out.close();
      std::filesystem::remove(temp);
      throw std::runtime_error("cannot write " + path.string() + " (disk full?)");
    }
  }
  std::filesystem::rename(temp, path);
}

template <typename Value>
void dataArray(std::ostream& out, const char* type, const char* name, int components,
               std::size_t count, Value value) {
  out << "        <DataArray type=\"" << type << "\" Name=\"" << name
      << "\" NumberOfComponents=\"" << components << "\" format=\"ascii\">\n";
  for (std::size_t i = 0; i < count; ++i) {
    out << (i % 8 == 0 ? "          " : " ");
    value(out, i);
    if (i % 8 == 7 || i + 1 == count) out << '\n';
  }
  out << "        </DataArray>\n";
}

float at(const std::vector<float>& v, std::size_t i) { return i < v.size() ? v[i] : 0.0f; }

}  // namespace

void writeVtp(const std::filesystem::path& path, const Snapshot& s) {
  const std::size_t n = s.size();
  writeAtomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"PolyData\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
        << "  <PolyData>\n"
        << "    <FieldData>\n"
        << "      <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
           "format=\"ascii\">"
        << s.time << "</DataArray>\n"
        << "    </FieldData>\n"
        << "    <Piece NumberOfPoints=\"" << n << "\" NumberOfVerts=\"" << n
        << "\" NumberOfLines=\"0\" NumberOfStrips=\"0\" NumberOfPolys=\"0\">\n"
        << "      <Points>\n";
    dataArray(out, "Float64", "position", 3, n,
              [&](std::ostream& o, std::size_t i) { o << s.x[i] << ' ' << s.y[i] << " 0"; });
    out << "      </Points>\n"
        << "      <PointData Scalars=\"radius\" Vectors=\"velocity\">\n";
    dataArray(out, "Float32", "radius", 1, n,
              [&](std::ostream& o, std::size_t i) { o << at(s.radius, i); });
    dataArray(out, "Float32", "velocity", 3, n, [&](std::ostream& o, std::size_t i) {
      o << at(s.vx, i) << ' ' << at(s.vy, i) << " 0";
    });
    dataArray(out, "Float32", "omega", 1, n,
              [&](std::ostream& o, std::size_t i) { o << at(s.omega, i); });
    dataArray(out, "Float32", "angle", 1, n,
              [&](std::ostream& o, std::size_t i) { o << at(s.angle, i); });
    dataArray(out, "Float32", "contact_force", 1, n,
              [&](std::ostream& o, std::size_t i) { o << at(s.contact_force, i); });
    dataArray(out, "UInt8", "kind", 1, n, [&](std::ostream& o, std::size_t i) {
      o << static_cast<int>(i < s.kind.size() ? s.kind[i] : BodyKind::kGrain);
    });
    dataArray(out, "UInt32", "id", 1, n, [&](std::ostream& o, std::size_t i) {
      o << (i < s.id.size() ? s.id[i] : static_cast<std::uint32_t>(i));
    });
    out << "      </PointData>\n"
        << "      <Verts>\n";
    // One vertex cell per body, so the points show without a filter.
    dataArray(out, "Int64", "connectivity", 1, n,
              [](std::ostream& o, std::size_t i) { o << i; });
    dataArray(out, "Int64", "offsets", 1, n, [](std::ostream& o, std::size_t i) { o << i + 1; });
    out << "      </Verts>\n"
        << "    </Piece>\n"
        << "  </PolyData>\n"
        << "</VTKFile>\n";
  });
}

void writePvd(const std::filesystem::path& path, const std::vector<PvdEntry>& entries) {
  writeAtomically(path, [&](std::ostream& out) {
    out << "<?xml version=\"1.0\"?>\n"
        << "<VTKFile type=\"Collection\" version=\"1.0\" byte_order=\"LittleEndian\">\n"
        << "  <Collection>\n";
    for (const PvdEntry& e : entries) {
      out << "    <DataSet timestep=\"" << e.time << "\" part=\"0\" file=\"" << e.file
          << "\"/>\n";
    }
    out << "  </Collection>\n"
        << "</VTKFile>\n";
  });
}

std::filesystem::path exportVtkSeries(const std::vector<Snapshot>& snapshots,
                                      const std::filesystem::path& dir, const std::string& stem) {
  std::filesystem::create_directories(dir);
  std::vector<PvdEntry> entries;
  for (std::size_t k = 0; k < snapshots.size(); ++k) {
    char name[64];
    std::snprintf(name, sizeof name, "%s_%05zu.vtp", stem.c_str(), k);
    writeVtp(dir / name, snapshots[k]);
    entries.push_back({snapshots[k].time, name});
  }
  const std::filesystem::path pvd = dir / (stem + ".pvd");
  writePvd(pvd, entries);
  return pvd;
}

}  // namespace crater
