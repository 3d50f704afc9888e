// SPDX-License-Identifier: MIT
// SPDX-FileCopyrightText: debond authors
//
// VTK XML writers. The whole file is built in one string (about 60 bytes per
// particle) and handed to writeFileAtomic; at 100k particles that is a few
// MB, far cheaper than the steps between two frames.
#include "io/vtu_writer.h"

#include <algorithm>
#include <charconv>
#include <stdexcept>
#include <string_view>

#include "io/atomic_file.h"
#include "io/csv_writer.h"

namespace debond {
namespace {

constexpr int kVtkVertex = 1;
constexpr int kVtkLine = 3;

std::string xmlEscape(std::string_view s) {
  std::string out;
  for (const char c : s) {
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      default:
        out += c;
    }
  }
  return out;
}

std::string xmlUnescape(std::string_view s) {
  std::string out;
  for (std::size_t k = 0; k < s.size(); ++k) {
    if (s[k] != '&') {
      out += s[k];
      continue;
    }
    const std::size_t end = s.find(';', k);
    const std::string_view ent = s.substr(k, end - k + 1);
    if (ent == "&amp;")
      out += '&';
    else if (ent == "&lt;")
      out += '<';
    else if (ent == "&gt;")
      out += '>';
    else if (ent == "&quot;")
      out += '"';
    else
      out += ent;
    k = end;
  }
  return out;
}

void appendInt(std::string& out, std::int64_t v) {
  char buf[24];
  out.append(buf, std::to_chars(buf, buf + sizeof buf, v).ptr);
}

// A field must have `want` entries; an optional one may also be empty.
void checkSize(std::size_t got, std::size_t want, const char* what, bool isOptional = true) {
  if (got != want && !(isOptional && got == 0)) {
    throw std::invalid_argument(std::string("VTU field '") + what + "' has " + std::to_string(got) +
                                " entries, expected " + std::to_string(want));
  }
}

void beginArray(std::string& out, const char* type, std::string_view name, int components) {
  out += "        <DataArray type=\"";
  out += type;
  out += '"';
  if (!name.empty()) {
    out += " Name=\"" + xmlEscape(name) + '"';
  }
  if (components > 1) {
    out += " NumberOfComponents=\"";
    appendInt(out, components);
    out += '"';
  }
  out += " format=\"ascii\">\n";
}

void endArray(std::string& out) { out += "\n        </DataArray>\n"; }

// Values separated by spaces, a line break every `perLine` values.
template <class T, class Put>
void appendValues(std::string& out, std::span<const T> values, int perLine, Put put) {
  for (std::size_t k = 0; k < values.size(); ++k) {
    if (k > 0) out += (k % static_cast<std::size_t>(perLine) == 0) ? '\n' : ' ';
    put(out, values[k]);
  }
}

void appendRealArray(std::string& out, std::string_view name, std::span<const Real> v) {
  beginArray(out, "Float64", name, 1);
  appendValues(out, v, 8, [](std::string& o, Real x) { appendNumber(o, x); });
  endArray(out);
}

void appendInt32Array(std::string& out, std::string_view name, std::span<const std::int32_t> v) {
  beginArray(out, "Int32", name, 1);
  appendValues(out, v, 16, [](std::string& o, std::int32_t x) { appendInt(o, x); });
  endArray(out);
}

// 2D vectors as 3-component tuples with z = 0, one tuple per line.
void appendVec2Array(std::string& out, std::string_view name, std::span<const Vec2> v) {
  beginArray(out, "Float64", name, 3);
  appendValues(out, v, 1, [](std::string& o, Vec2 p) {
    appendNumber(o, p.x);
    o += ' ';
    appendNumber(o, p.y);
    o += " 0";
  });
  endArray(out);
}

void appendVec3Array(std::string& out, std::string_view name, std::span<const Vec3> v) {
  beginArray(out, "Float64", name, 3);
  appendValues(out, v, 1, [](std::string& o, Vec3 p) {
    appendNumber(o, p.x);
    o += ' ';
    appendNumber(o, p.y);
    o += ' ';
    appendNumber(o, p.z);
  });
  endArray(out);
}

void appendHeader(std::string& out, std::optional<double> time, std::size_t points,
                  std::size_t cells) {
  out += "<?xml version=\"1.0\"?>\n";
  out +=
      "<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\"LittleEndian\" "
      "header_type=\"UInt64\">\n";
  out += "  <UnstructuredGrid>\n";
  if (time) {
    out += "    <FieldData>\n";
    out +=
        "        <DataArray type=\"Float64\" Name=\"TimeValue\" NumberOfTuples=\"1\" "
        "format=\"ascii\">\n";
    appendNumber(out, *time);
    endArray(out);
    out += "    </FieldData>\n";
  }
  out += "    <Piece NumberOfPoints=\"";
  appendInt(out, static_cast<std::int64_t>(points));
  out += "\" NumberOfCells=\"";
  appendInt(out, static_cast<std::int64_t>(cells));
  out += "\">\n";
}

// <Points> and <Cells>: `vertsPerCell` consecutive connectivity entries per
// cell. The points are the discs' (z = 0) unless `points3` holds spheres'.
void appendGeometry(std::string& out, std::span<const Vec2> points, std::span<const Vec3> points3,
                    std::span<const std::int64_t> connectivity, int vertsPerCell, int cellType) {
  out += "      <Points>\n";
  if (points3.empty())
    appendVec2Array(out, "", points);
  else
    appendVec3Array(out, "", points3);
  out += "      </Points>\n      <Cells>\n";
  beginArray(out, "Int64", "connectivity", 1);
  appendValues(out, connectivity, 16, [](std::string& o, std::int64_t x) { appendInt(o, x); });
  endArray(out);
  const std::size_t cells = connectivity.size() / static_cast<std::size_t>(vertsPerCell);
  beginArray(out, "Int64", "offsets", 1);
  for (std::size_t c = 0; c < cells; ++c) {
    if (c > 0) out += (c % 16 == 0) ? '\n' : ' ';
    appendInt(out, static_cast<std::int64_t>((c + 1) * static_cast<std::size_t>(vertsPerCell)));
  }
  endArray(out);
  beginArray(out, "UInt8", "types", 1);
  for (std::size_t c = 0; c < cells; ++c) {
    if (c > 0) out += (c % 32 == 0) ? '\n' : ' ';
    appendInt(out, cellType);
  }
  endArray(out);
  out += "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace

void writeParticlesVtu(const std::filesystem::path& path, const ParticlesVtuView& view) {
  const bool spheres = !view.pos3.empty();
  if (spheres && !view.pos.empty())
    throw std::invalid_argument("give the particle centres as discs or as spheres, not both");
  const std::size_t n = spheres ? view.pos3.size() : view.pos.size();
  checkSize(view.radius.size(), n, "radius", false);
  checkSize(view.velocity.size(), n, "velocity");
  checkSize(view.velocity3.size(), n, "velocity");
  checkSize(view.spin3.size(), n, "spin");
  checkSize(view.group.size(), n, "group");
  checkSize(view.stress.size(), n, "stress");
  checkSize(view.stress3.size(), n, "stress");
  for (const VtuScalarField& f : view.extra) checkSize(f.values.size(), n, f.name.c_str());

  std::string out;
  out.reserve(256 + n * 96);
  appendHeader(out, view.time, n, n);
  out += "      <PointData Scalars=\"radius\"";
  if (!view.velocity.empty() || !view.velocity3.empty()) out += " Vectors=\"velocity\"";
  out += ">\n";
  appendRealArray(out, "radius", view.radius);
  if (!view.velocity.empty()) appendVec2Array(out, "velocity", view.velocity);
  if (!view.velocity3.empty()) appendVec3Array(out, "velocity", view.velocity3);
  if (!view.spin3.empty()) appendVec3Array(out, "spin", view.spin3);
  if (!view.group.empty()) appendInt32Array(out, "group", view.group);
  if (!view.stress.empty()) {
    out +=
        "        <DataArray type=\"Float64\" Name=\"stress\" NumberOfComponents=\"3\" "
        "ComponentName0=\"xx\" ComponentName1=\"yy\" ComponentName2=\"xy\" format=\"ascii\">\n";
    appendValues(out, view.stress, 1, [](std::string& o, const Stress2D& s) {
      appendNumber(o, s.xx);
      o += ' ';
      appendNumber(o, s.yy);
      o += ' ';
      appendNumber(o, s.xy);
    });
    endArray(out);
  }
  if (!view.stress3.empty()) {
    out +=
        "        <DataArray type=\"Float64\" Name=\"stress\" NumberOfComponents=\"6\" "
        "ComponentName0=\"xx\" ComponentName1=\"yy\" ComponentName2=\"zz\" "
        "ComponentName3=\"xy\" ComponentName4=\"yz\" ComponentName5=\"xz\" "
        "format=\"ascii\">\n";
    appendValues(out, view.stress3, 1, [](std::string& o, const Stress3D& s) {
      const Real c[6] = {s.xx, s.yy, s.zz, s.xy, s.yz, s.xz};
      for (int k = 0; k < 6; ++k) {
        if (k > 0) o += ' ';
        appendNumber(o, c[k]);
      }
    });
    endArray(out);
  }
  for (const VtuScalarField& f : view.extra) appendRealArray(out, f.name, f.values);
  out += "      </PointData>\n";

  // One vertex cell per particle: connectivity 0..n-1.
  std::vector<std::int64_t> connectivity(n);
  for (std::size_t k = 0; k < n; ++k) connectivity[k] = static_cast<std::int64_t>(k);
  appendGeometry(out, view.pos, view.pos3, connectivity, 1, kVtkVertex);
  writeFileAtomic(path, out);
}

void writeBondsVtu(const std::filesystem::path& path, const BondsVtuView& view) {
  const std::size_t m = view.i.size();
  checkSize(view.j.size(), m, "j", false);
  checkSize(view.kind.size(), m, "kind");
  checkSize(view.state.size(), m, "state");
  checkSize(view.force.size(), m, "force");
  for (const VtuScalarField& f : view.extra) checkSize(f.values.size(), m, f.name.c_str());

  std::vector<std::int64_t> connectivity(2 * m);
  const std::size_t points = view.points3.empty() ? view.points.size() : view.points3.size();
  const auto pointCount = static_cast<std::int64_t>(points);
  for (std::size_t k = 0; k < m; ++k) {
    const std::int64_t a = view.i[k];
    const std::int64_t b = view.j[k];
    if (a < 0 || a >= pointCount || b < 0 || b >= pointCount) {
      throw std::invalid_argument("bond " + std::to_string(k) + " refers to a point outside 0.." +
                                  std::to_string(pointCount - 1));
    }
    connectivity[2 * k] = a;
    connectivity[2 * k + 1] = b;
  }

  std::string out;
  out.reserve(256 + points * 48 + m * 48);
  appendHeader(out, view.time, points, m);
  out += "      <CellData>\n";
  if (!view.kind.empty()) appendInt32Array(out, "kind", view.kind);
  if (!view.state.empty()) appendInt32Array(out, "state", view.state);
  if (!view.force.empty()) appendRealArray(out, "force", view.force);
  for (const VtuScalarField& f : view.extra) appendRealArray(out, f.name, f.values);
  out += "      </CellData>\n";
  appendGeometry(out, view.points, view.points3, connectivity, 2, kVtkLine);
  writeFileAtomic(path, out);
}

void PvdIndex::add(double time, std::string file, int part) {
  m_entries.push_back({time, std::move(file), part});
}

void PvdIndex::eraseAfter(double time) {
  std::erase_if(m_entries, [time](const Entry& e) { return e.time > time; });
}

void PvdIndex::write(const std::filesystem::path& path) const {
  std::string out =
      "<?xml version=\"1.0\"?>\n"
      "<VTKFile type=\"Collection\" version=\"0.1\" byte_order=\"LittleEndian\">\n"
      "  <Collection>\n";
  for (const Entry& e : m_entries) {
    out += "    <DataSet timestep=\"";
    appendNumber(out, e.time);
    out += "\" group=\"\" part=\"";
    appendInt(out, e.part);
    out += "\" file=\"" + xmlEscape(e.file) + "\"/>\n";
  }
  out += "  </Collection>\n</VTKFile>\n";
  writeFileAtomic(path, out);
}

PvdIndex PvdIndex::read(const std::filesystem::path& path) {
  const std::string text = readFile(path);
  auto attribute = [&](std::string_view tag, std::string_view name) -> std::string {
    std::string key(1, ' ');
    key.append(name).append("=\"");
    const std::size_t at = tag.find(key);
    if (at == std::string_view::npos) {
      throw std::runtime_error("PVD '" + path.string() + "': DataSet without " + std::string(name));
    }
    const std::size_t from = at + key.size();
    return xmlUnescape(tag.substr(from, tag.find('"', from) - from));
  };
  PvdIndex index;
  for (std::size_t at = text.find("<DataSet"); at != std::string::npos;
       at = text.find("<DataSet", at + 1)) {
    const std::string_view tag(text.data() + at, text.find('>', at) - at);
    const std::string timeText = attribute(tag, "timestep");
    const std::string partText = attribute(tag, "part");
    double time = 0;
    int part = 0;
    const auto t = std::from_chars(timeText.data(), timeText.data() + timeText.size(), time);
    const auto p = std::from_chars(partText.data(), partText.data() + partText.size(), part);
    if (t.ec != std::errc() || p.ec != std::errc()) {
      throw std::runtime_error("PVD '" + path.string() + "': bad DataSet entry");
    }
    index.add(time, attribute(tag, "file"), part);
  }
  return index;
}

}  // namespace debond
