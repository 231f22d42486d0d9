#include "rodbed/case/case_loader.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "rodbed/case/closure_shapes.hpp"
#include "rodbed/case/coupling_models.hpp"
#include "rodbed/case/coupling_presets.hpp"
#include "rodbed/case/derived.hpp"
#include "rodbed/case/schema.hpp"
#include "rodbed/core/error.hpp"
#include "rodbed/core/spring_dashpot.hpp"
#include "rodbed/shape/spherocylinder.hpp"

namespace rodbed {

long long Case::total_particles() const {
  long long n = 0;
  for (const auto& p : particles) n += p.count;
  return n;
}

Vec3 Case::gas_cell_size() const {
  return {domain[0] / gas.cells[0], domain[1] / gas.cells[1], domain[2] / gas.cells[2]};
}

std::size_t edit_distance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diag = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diag = up;
    }
  }
  return row[b.size()];
}

namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> parts;
  std::string cur;
  for (char ch : s) {
    if (ch == sep) {
      parts.push_back(cur);
      cur.clear();
    } else {
      cur += ch;
    }
  }
  parts.push_back(cur);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() &&
         std::all_of(s.begin(), s.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
}

// All valid full key paths, with list entries written as "list.N.key" -> "list[].key".
std::vector<std::string> all_paths() {
  std::vector<std::string> paths;
  for (const auto& k : case_schema()) paths.push_back(k.full_path());
  return paths;
}

std::string suggestion(const std::string& bad) {
  std::string best;
  std::size_t best_d = std::numeric_limits<std::size_t>::max();
  for (const auto& p : all_paths()) {
    // compare with the whole path and with its last component, so "inlet_velocty" finds
    // "gas.inlet_velocity" when written inside the gas section
    std::size_t d = edit_distance(bad, p);
    const auto dot = p.rfind('.');
    const auto bad_dot = bad.rfind('.');
    if (dot != std::string::npos) {
      const std::string tail = p.substr(dot + 1);
      const std::string bad_tail = bad_dot == std::string::npos ? bad : bad.substr(bad_dot + 1);
      const std::string bad_head = bad_dot == std::string::npos ? "" : bad.substr(0, bad_dot);
      const std::string head = p.substr(0, dot);
      if (bad_head == head || bad_head.empty()) d = std::min(d, edit_distance(bad_tail, tail));
    }
    if (d < best_d) {
      best_d = d;
      best = p;
    }
  }
  return best;
}

const KeyDef* find_key(const std::string& list, const std::string& path) {
  for (const auto& k : case_schema())
    if (k.list == list && k.path == path) return &k;
  return nullptr;
}

bool is_list(const std::string& path) {
  for (const auto& l : case_lists())
    if (l.path == path) return true;
  return false;
}

bool is_section(const std::string& list, const std::string& prefix) {
  for (const auto& k : case_schema())
    if (k.list == list && k.path.rfind(prefix + ".", 0) == 0) return true;
  for (const auto& l : case_lists())
    if (list.empty() && l.path.rfind(prefix + ".", 0) == 0) return true;
  return false;
}

// The one wording of an out-of-range value, for the case file, --set and the command line.
std::string out_of_range(const KeyDef& k, double v) {
  return fmt::format("value {:g} is outside the allowed range {} ({})", v, k.range.describe(),
                     k.unit);
}

class Reader {
 public:
  Reader(std::string file, Case& c, std::set<std::string>& set_keys)
      : file_(std::move(file)), c_(c), set_keys_(set_keys) {}

  void read_map(const YAML::Node& node, const std::string& list, std::size_t index,
                const std::string& prefix, const std::string& shown_prefix) {
    if (!node.IsMap())
      throw InputError(file_, shown_prefix.empty() ? "(top level)" : shown_prefix,
                       "expected a mapping of keys to values");
    // yaml-cpp keeps every entry of a mapping, and reading them in turn would let the last of
    // two equal keys win silently: a key given twice is refused.
    std::set<std::string> seen;
    for (const auto& kv : node) {
      const std::string name = kv.first.as<std::string>();
      if (!seen.insert(name).second) {
        const int line = kv.first.Mark().line;
        const std::string shown = shown_prefix.empty() ? name : shown_prefix + "." + name;
        throw InputError(
            file_, shown,
            line >= 0 ? fmt::format("key given twice (again on line {}); remove one", line + 1)
                      : "key given twice; remove one");
      }
      const std::string path = prefix.empty() ? name : prefix + "." + name;
      const std::string shown = shown_prefix.empty() ? name : shown_prefix + "." + name;
      if (list.empty() && is_list(path)) {
        read_list(kv.second, path, shown);
      } else if (const KeyDef* k = find_key(list, path)) {
        set_keys_.insert(k->full_path());
        k->set(c_, index, convert(*k, kv.second, shown));
      } else if (is_section(list, path)) {
        read_map(kv.second, list, index, path, shown);
      } else {
        const std::string full = list.empty() ? path : list + "[]." + path;
        throw InputError(file_, shown,
                         fmt::format("unknown key; did you mean '{}'?", suggestion(full)));
      }
    }
  }

 private:
  void read_list(const YAML::Node& node, const std::string& path, const std::string& shown) {
    if (!node.IsSequence()) throw InputError(file_, shown, "expected a list (YAML sequence)");
    for (const auto& l : case_lists()) {
      if (l.path != path) continue;
      l.resize(c_, node.size());
      for (std::size_t i = 0; i < node.size(); ++i)
        read_map(node[i], path, i, "", fmt::format("{}[{}]", shown, i));
    }
  }

  double as_number(const YAML::Node& n, const std::string& shown, const KeyDef& k) {
    double v = 0;
    if (!n.IsScalar() || !YAML::convert<double>::decode(n, v))
      throw InputError(file_, shown,
                       fmt::format("expected a number ({}), got '{}'", k.unit,
                                   n.IsScalar() ? n.Scalar() : "a non-scalar"));
    if (!k.range.contains(v)) throw InputError(file_, shown, out_of_range(k, v));
    return v;
  }

  CaseValue convert(const KeyDef& k, const YAML::Node& n, const std::string& shown) {
    switch (k.kind) {
      case KeyKind::Bool: {
        bool b = false;
        if (!n.IsScalar() || !YAML::convert<bool>::decode(n, b))
          throw InputError(file_, shown, "expected true or false");
        return b;
      }
      case KeyKind::Int: {
        const double v = as_number(n, shown, k);
        if (std::floor(v) != v) throw InputError(file_, shown, "expected a whole number");
        return static_cast<long long>(v);
      }
      case KeyKind::Double:
        return as_number(n, shown, k);
      case KeyKind::String:
        if (!n.IsScalar()) throw InputError(file_, shown, "expected a string");
        return n.Scalar();
      case KeyKind::Choice: {
        if (!n.IsScalar()) throw InputError(file_, shown, "expected one of the listed names");
        const std::string s = n.Scalar();
        if (std::find(k.choices.begin(), k.choices.end(), s) == k.choices.end()) {
          std::string all;
          for (const auto& c : k.choices) all += (all.empty() ? "" : ", ") + c;
          throw InputError(file_, shown, fmt::format("unknown name '{}'; valid: {}", s, all));
        }
        return s;
      }
      case KeyKind::Vector3:
      case KeyKind::Integer3: {
        if (!n.IsSequence() || n.size() != 3)
          throw InputError(file_, shown, "expected a list of 3 numbers, e.g. [0.1, 0.014, 1.0]");
        Vec3 v;
        for (std::size_t i = 0; i < 3; ++i) v[static_cast<int>(i)] = as_number(n[i], shown, k);
        if (k.kind == KeyKind::Vector3) return v;
        Int3 iv{};
        for (int i = 0; i < 3; ++i) {
          if (std::floor(v[i]) != v[i]) throw InputError(file_, shown, "expected whole numbers");
          iv[static_cast<std::size_t>(i)] = static_cast<int>(v[i]);
        }
        return iv;
      }
    }
    return {};
  }

  std::string file_;
  Case& c_;
  std::set<std::string>& set_keys_;
};

// Returns root with the value at path replaced (path components: map keys or list indices).
YAML::Node with_value(const YAML::Node& root, const std::vector<std::string>& path,
                      std::size_t depth, const YAML::Node& value, const std::string& shown) {
  if (depth == path.size()) return value;
  YAML::Node out = root.IsDefined() && !root.IsNull() ? YAML::Clone(root) : YAML::Node();
  const std::string& part = path[depth];
  if (is_index(part)) {
    const std::size_t idx = std::stoul(part);
    if (!out.IsSequence() || idx > out.size())
      throw InputError("--set", shown,
                       fmt::format("list index {} does not exist (the list has {} entries)", idx,
                                   out.IsSequence() ? out.size() : 0));
    YAML::Node child = idx < out.size() ? out[idx] : YAML::Node();
    YAML::Node replaced = with_value(child, path, depth + 1, value, shown);
    if (idx < out.size()) {
      out[idx] = replaced;
    } else {
      out.push_back(replaced);
    }
    return out;
  }
  if (out.IsDefined() && !out.IsNull() && !out.IsMap())
    throw InputError("--set", shown, "cannot set a key inside a value that is not a mapping");
  YAML::Node child = out[part] ? YAML::Node(out[part]) : YAML::Node();
  out[part] = with_value(child, path, depth + 1, value, shown);
  return out;
}

void check_override_path(const std::string& key) {
  // strip list indices: particles.0.count -> particles[].count
  std::string canon;
  for (const auto& part : split(key, '.')) {
    if (is_index(part)) {
      canon += "[]";
    } else {
      canon += (canon.empty() ? "" : ".") + part;
    }
  }
  for (const auto& p : all_paths())
    if (p == canon || p.rfind(canon + ".", 0) == 0 || p.rfind(canon + "[]", 0) == 0) return;
  throw InputError("--set", key, fmt::format("unknown key; did you mean '{}'?", suggestion(canon)));
}

// Writes the preset's drag law and voidage correction (coupling_presets.hpp) into the case;
// a drag or voidage the file sets to another model conflicts with the preset.
void apply_preset(Case& c, const std::set<std::string>& set_keys, const std::string& file) {
  const CouplingPreset* p = find_coupling_preset(c.coupling.preset);
  if (p == nullptr) return;  // custom: the file's coupling.drag and coupling.voidage hold
  const std::string drag(model_name(drag_laws(), p->drag));
  const std::string voidage(model_name(voidage_corrections(), p->voidage));
  if (set_keys.count("coupling.drag") && c.coupling.drag != drag)
    throw InputError(file, "coupling.drag",
                     fmt::format("'{}' conflicts with coupling.preset {} (drag {}); set "
                                 "coupling.preset: {} to choose the drag law yourself",
                                 c.coupling.drag, p->name, drag, kCustomPreset));
  if (set_keys.count("coupling.voidage") && c.coupling.voidage != voidage)
    throw InputError(file, "coupling.voidage",
                     fmt::format("'{}' conflicts with coupling.preset {} (voidage {}); set "
                                 "coupling.preset: {} to choose it yourself",
                                 c.coupling.voidage, p->name, voidage, kCustomPreset));
  c.coupling.drag = drag;
  c.coupling.voidage = voidage;
}

Case parse(const YAML::Node& root_in, const std::string& file,
           const std::vector<std::string>& overrides) {
  YAML::Node root = root_in;
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set", o, "expected key.path=value, e.g. gas.inlet_velocity=2.0");
    const std::string key = o.substr(0, eq);
    check_override_path(key);
    YAML::Node value;
    try {
      value = YAML::Load(o.substr(eq + 1));
    } catch (const YAML::Exception& e) {
      throw InputError("--set", key, std::string("value is not valid YAML: ") + e.what());
    }
    root = with_value(root, split(key, '.'), 0, value, key);
  }
  Case c;
  c.source_file = file;
  std::set<std::string> set_keys;
  if (root.IsDefined() && !root.IsNull()) {
    Reader reader(file, c, set_keys);
    reader.read_map(root, "", 0, "", "");
  }
  apply_preset(c, set_keys, file);
  for (std::size_t i = 0; i < c.walls.planes.size(); ++i) {
    auto& n = c.walls.planes[i].normal;
    if (n.norm() < 1e-12)
      throw InputError(file, fmt::format("walls.planes[{}].normal", i), "must not be zero");
    n.normalize();
  }
  validate_case_physics(c);
  c.warnings = check_closure_shapes(c);
  return c;
}

}  // namespace

void check_key_range(const std::string& source, const std::string& shown, const std::string& key,
                     double value) {
  const KeyDef* k = find_key("", key);
  if (k == nullptr) throw std::logic_error("check_key_range: no case key " + key);
  if (!k->range.contains(value)) throw InputError(source, shown, out_of_range(*k, value));
}

void require_rods(const Case& c) {
  if (c.particles.empty())
    throw InputError(c.source_file, "particles",
                     "no rod species: a simulation needs at least one particles entry with "
                     "count > 0");
  if (c.total_particles() == 0)
    throw InputError(c.source_file, "particles[].count",
                     "every species has count 0: a simulation needs at least one rod");
}

std::vector<std::string> case_warnings(const Case& c) {
  std::vector<std::string> w;
  if (c.time.average_start >= c.time.end)
    w.push_back(fmt::format(
        "{}: time.average_start = {:g} s is not before time.end = {:g} s, so there is no "
        "measuring window; the means are taken over the second half of the run, [{:g}, {:g}] s",
        c.source_file, c.time.average_start, c.time.end, 0.5 * c.time.end, c.time.end));
  return w;
}

void validate_case_physics(const Case& c) {
  const std::string& f = c.source_file;
  const double min_side = c.domain.minCoeff();
  double solids_volume = 0;
  double shortest_contact = std::numeric_limits<double>::infinity();
  double smallest_mass = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < c.particles.size(); ++i) {
    const auto& p = c.particles[i];
    if (p.length < p.diameter)
      throw InputError(f, fmt::format("particles[{}].length", i),
                       fmt::format("total length {:g} m is shorter than the diameter {:g} m; use "
                                   "length = diameter for a sphere",
                                   p.length, p.diameter));
    if (p.length >= min_side)
      throw InputError(f, fmt::format("particles[{}].length", i),
                       fmt::format("a rod of length {:g} m cannot fit a box whose smallest side "
                                   "is {:g} m (domain.size)",
                                   p.length, min_side));
    const auto shape = Spherocylinder::from_total_length(p.diameter, p.length);
    solids_volume += static_cast<double>(p.count) * shape.volume();
    smallest_mass = std::min(smallest_mass, shape.volume() * p.density);
  }
  const double box_volume = c.domain.prod();
  if (solids_volume > 0.6 * box_volume)
    throw InputError(f, "particles",
                     fmt::format("the rods' volume {:.4g} m^3 exceeds 60% of the box volume {:.4g} "
                                 "m^3: they cannot fit",
                                 solids_volume, box_volume));
  if (std::isfinite(smallest_mass)) {
    // Shortest contact: two of the lightest rods (a wall contact with M_eff = m lasts longer).
    shortest_contact =
        contact_time(0.5 * smallest_mass, c.contact.stiffness_normal, c.contact.restitution_normal);
    for (const auto& [key, dt] : {std::pair{"time.dem_step", c.time.dem_step},
                                  std::pair{"packing.dem_step", c.packing.dem_step}}) {
      if (dt > 0.1 * shortest_contact)
        throw InputError(f, key,
                         fmt::format("step {:g} s is larger than a tenth of the binary contact "
                                     "time ({:.4g} s); allowed range (0, {:.4g}]",
                                     dt, shortest_contact, 0.1 * shortest_contact));
    }
  }
  (void)dem_steps_per_gas_step(c);  // refuses a gas step that is not a whole multiple
  if (c.gas.cell_size.maxCoeff() > 0) {
    for (int d = 0; d < 3; ++d) {
      const double n = c.domain[d] / c.gas.cell_size[d];
      if (c.gas.cell_size[d] <= 0 || std::abs(n - std::round(n)) > 1e-6 * n)
        throw InputError(f, "gas.cell_size",
                         fmt::format("cells of {:g} m do not tile the domain side {:g} m "
                                     "(direction {}); choose a size that divides it",
                                     c.gas.cell_size[d], c.domain[d], "xyz"[d]));
    }
  }
}

Case load_case_from_string(const std::string& yaml_text, const std::string& name,
                           const std::vector<std::string>& overrides) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw InputError(name, fmt::format("line {}", e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
  if (!root.IsDefined() || root.IsNull())
    throw InputError(name, "(file)",
                     "the case file is empty: it sets no keys (a case needs at "
                     "least a particles list)");
  Case c = parse(root, name, overrides);
  // cell_size, when given, decides the grid
  if (c.gas.cell_size.maxCoeff() > 0)
    for (int d = 0; d < 3; ++d)
      c.gas.cells[static_cast<std::size_t>(d)] =
          static_cast<int>(std::lround(c.domain[d] / c.gas.cell_size[d]));
  return c;
}

Case load_case(const std::string& file, const std::vector<std::string>& overrides) {
  std::error_code ec;
  if (std::filesystem::is_directory(file, ec))
    throw InputError(file, "(file)", "is a folder, not a case file (YAML)");
  std::ifstream in(file);
  if (!in) throw InputError(file, "(file)", "cannot open the case file");
  std::stringstream buf;
  buf << in.rdbuf();
  return load_case_from_string(buf.str(), file, overrides);
}

namespace {

// A key path and its YAML value text, emitted as nested maps in first-appearance order.
struct Entry {
  std::vector<std::string> parts;
  YAML::Node value;
};

void emit_group(YAML::Emitter& out, const std::vector<Entry>& entries, std::size_t depth) {
  out << YAML::BeginMap;
  std::vector<std::string> order;
  for (const auto& e : entries)
    if (std::find(order.begin(), order.end(), e.parts[depth]) == order.end())
      order.push_back(e.parts[depth]);
  for (const auto& name : order) {
    std::vector<Entry> sub;
    const YAML::Node* leaf = nullptr;
    for (const auto& e : entries) {
      if (e.parts[depth] != name) continue;
      if (e.parts.size() == depth + 1) {
        leaf = &e.value;
      } else {
        sub.push_back(e);
      }
    }
    out << YAML::Key << name << YAML::Value;
    if (leaf) {
      out << *leaf;
    } else {
      emit_group(out, sub, depth + 1);
    }
  }
  out << YAML::EndMap;
}

}  // namespace

std::string case_to_yaml(const Case& c) {
  std::vector<Entry> entries;
  for (const auto& k : case_schema()) {
    if (!k.list.empty()) continue;
    const YAML::Node v = YAML::Load(format_value(k.get(c, 0)));
    entries.push_back({split(k.path, '.'), v});
  }
  for (const auto& l : case_lists()) {
    YAML::Node seq(YAML::NodeType::Sequence);
    for (std::size_t i = 0; i < l.size(c); ++i) {
      YAML::Node entry(YAML::NodeType::Map);
      for (const auto& k : case_schema())
        if (k.list == l.path) entry[k.path] = YAML::Load(format_value(k.get(c, i)));
      seq.push_back(entry);
    }
    entries.push_back({split(l.path, '.'), seq});
  }
  YAML::Emitter out;
  emit_group(out, entries, 0);
  return std::string("# resolved case (defaults and overrides applied) written by rodbed\n") +
         out.c_str() + "\n";
}

}  // namespace rodbed
