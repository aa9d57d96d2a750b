#include "splinepace/io/svg_path.hpp"

#include <tinyxml2.h>

#include <array>
#include <cctype>
#include <charconv>
#include <cmath>

#include "splinepace/detail/charconv.hpp"
#include "splinepace/error.hpp"
#include "splinepace/io/text.hpp"

namespace splinepace::io {
namespace {

using Affine = std::array<double, 6>;  // x' = a x + c y + e, y' = b x + d y + f (SVG's matrix order)

Affine compose(const Affine& m, const Affine& n) {  // the product m n: n is applied first
  return {m[0] * n[0] + m[2] * n[1], m[1] * n[0] + m[3] * n[1], m[0] * n[2] + m[2] * n[3],
          m[1] * n[2] + m[3] * n[3], m[0] * n[4] + m[2] * n[5] + m[4], m[1] * n[4] + m[3] * n[5] + m[5]};
}

Vec2 transformed(const Affine& m, const Vec2& p) { return {{m[0] * p[0] + m[2] * p[1] + m[4], m[1] * p[0] + m[3] * p[1] + m[5]}}; }

class PathReader {
 public:
  PathReader(std::string_view d, std::string where) : d_(d), where_(std::move(where)) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw Error(ErrorCode::parse_error, where_ + ": " + what + " at position " + std::to_string(pos_ + 1));
  }
  void skip() {
    while (pos_ < d_.size() && (std::isspace(static_cast<unsigned char>(d_[pos_])) || d_[pos_] == ',')) ++pos_;
  }
  bool at_end() {
    skip();
    return pos_ >= d_.size();
  }
  bool number_next() {
    skip();
    if (pos_ >= d_.size()) return false;
    const char c = d_[pos_];
    return std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.';
  }
  char command() {
    skip();
    const char c = d_[pos_];
    if (!std::isalpha(static_cast<unsigned char>(c))) fail(std::string("expected a command letter, got '") + c + "'");
    ++pos_;
    return c;
  }
  double number() {
    skip();
    const char* first = d_.data() + pos_;
    const char* last = d_.data() + d_.size();
    if (first < last && *first == '+') ++first;
    double v = 0;
    const auto r = detail::from_chars(first, last, v);
    if (r.ec != std::errc() || !std::isfinite(v)) fail("expected a finite number");
    pos_ = static_cast<std::size_t>(r.ptr - d_.data());
    return v;
  }
  Vec2 point() {
    const double x = number();
    return {{x, number()}};
  }

 private:
  std::string_view d_;
  std::string where_;
  std::size_t pos_ = 0;
};

BezierSegment<2> line(const Vec2& a, const Vec2& b) { return {{a, a + (b - a) / 3.0, a + (b - a) * (2.0 / 3.0), b}}; }

}  // namespace

std::vector<BezierSegment<2>> parse_svg_path(std::string_view d, std::optional<std::size_t> subpath,
                                             const std::string& where) {
  PathReader in(d, where);
  std::vector<std::vector<BezierSegment<2>>> paths;
  Vec2 cur{}, start{}, last_control{};
  char previous = 0;
  bool have_point = false;
  while (!in.at_end()) {
    const char c = in.command();
    const bool rel = std::islower(static_cast<unsigned char>(c)) != 0;
    const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    const auto offset = [&](const Vec2& p) { return rel ? cur + p : p; };
    if (up != 'M' && !have_point) in.fail("a path must start with M");
    bool first = true;
    do {
      switch (up) {
        case 'M': {
          const Vec2 p = offset(in.point());
          if (first) {
            paths.emplace_back();
            cur = start = p;
          } else {
            paths.back().push_back(line(cur, p));  // implicit L
            cur = p;
          }
          have_point = true;
          break;
        }
        case 'L': {
          const Vec2 p = offset(in.point());
          paths.back().push_back(line(cur, p));
          cur = p;
          break;
        }
        case 'H': {
          const double x = in.number();
          const Vec2 p{{rel ? cur[0] + x : x, cur[1]}};
          paths.back().push_back(line(cur, p));
          cur = p;
          break;
        }
        case 'V': {
          const double y = in.number();
          const Vec2 p{{cur[0], rel ? cur[1] + y : y}};
          paths.back().push_back(line(cur, p));
          cur = p;
          break;
        }
        case 'C': {
          const Vec2 c1 = offset(in.point()), c2 = offset(in.point()), p = offset(in.point());
          paths.back().push_back({{cur, c1, c2, p}});
          last_control = c2;
          cur = p;
          break;
        }
        case 'S': {
          const char prev = static_cast<char>(std::toupper(static_cast<unsigned char>(previous)));
          const Vec2 c1 = prev == 'C' || prev == 'S' ? cur * 2.0 - last_control : cur;
          const Vec2 c2 = offset(in.point()), p = offset(in.point());
          paths.back().push_back({{cur, c1, c2, p}});
          last_control = c2;
          cur = p;
          break;
        }
        case 'Q':
        case 'T': {
          const char prev = static_cast<char>(std::toupper(static_cast<unsigned char>(previous)));
          const Vec2 q = up == 'Q' ? offset(in.point()) : (prev == 'Q' || prev == 'T' ? cur * 2.0 - last_control : cur);
          const Vec2 p = offset(in.point());
          // Degree elevation: the cubic with the same curve as the quadratic (cur, q, p).
          paths.back().push_back({{cur, cur + (q - cur) * (2.0 / 3.0), p + (q - p) * (2.0 / 3.0), p}});
          last_control = q;
          cur = p;
          break;
        }
        case 'Z':
          if (!(cur == start)) paths.back().push_back(line(cur, start));
          cur = start;
          break;
        case 'A':
          in.fail("arcs (A) are not supported; convert them to curves in the editor (Inkscape: Path > Object to Path)");
        default:
          in.fail(std::string("unknown path command '") + c + "'");
      }
      previous = c;
      first = false;
    } while (up != 'Z' && in.number_next());
  }
  std::vector<std::vector<BezierSegment<2>>> drawn;
  for (auto& p : paths)
    if (!p.empty()) drawn.push_back(std::move(p));
  if (drawn.empty()) throw Error(ErrorCode::parse_error, where + ": the path draws nothing");
  if (subpath) {
    if (*subpath < 1 || *subpath > drawn.size())
      throw Error(ErrorCode::invalid_argument, where + ": --subpath " + std::to_string(*subpath) + " is out of range; the path has " +
                                                   std::to_string(drawn.size()) + " subpaths");
    return drawn[*subpath - 1];
  }
  if (drawn.size() > 1)
    throw Error(ErrorCode::parse_error, where + ": the path has " + std::to_string(drawn.size()) +
                                            " subpaths; choose one with --subpath N (1-based)");
  return drawn.front();
}

namespace {

/// The transform attribute as a matrix.
Affine parse_transform(const char* text, const std::string& where) {
  Affine m{1, 0, 0, 1, 0, 0};
  if (!text) return m;
  std::string_view s(text);
  std::size_t pos = 0;
  while (pos < s.size()) {
    while (pos < s.size() && (std::isspace(static_cast<unsigned char>(s[pos])) || s[pos] == ',')) ++pos;
    if (pos >= s.size()) break;
    const std::size_t open = s.find('(', pos), close = s.find(')', pos);
    if (open == std::string_view::npos || close == std::string_view::npos || close < open)
      throw Error(ErrorCode::parse_error, where + ": cannot read the transform '" + std::string(s) + "'");
    std::string name(s.substr(pos, open - pos));
    while (!name.empty() && std::isspace(static_cast<unsigned char>(name.back()))) name.pop_back();
    std::vector<double> v;
    std::string_view args = s.substr(open + 1, close - open - 1);
    std::size_t q = 0;
    while (q < args.size()) {
      while (q < args.size() && (std::isspace(static_cast<unsigned char>(args[q])) || args[q] == ',')) ++q;
      if (q >= args.size()) break;
      double x = 0;
      const auto r = detail::from_chars(args.data() + q, args.data() + args.size(), x);
      if (r.ec != std::errc()) throw Error(ErrorCode::parse_error, where + ": cannot read the transform '" + std::string(s) + "'");
      v.push_back(x);
      q = static_cast<std::size_t>(r.ptr - args.data());
    }
    const double pi = std::acos(-1.0);
    Affine t{1, 0, 0, 1, 0, 0};
    if (name == "matrix" && v.size() == 6) t = {v[0], v[1], v[2], v[3], v[4], v[5]};
    else if (name == "translate" && (v.size() == 1 || v.size() == 2)) t = {1, 0, 0, 1, v[0], v.size() == 2 ? v[1] : 0};
    else if (name == "scale" && (v.size() == 1 || v.size() == 2)) t = {v[0], 0, 0, v.size() == 2 ? v[1] : v[0], 0, 0};
    else if (name == "rotate" && (v.size() == 1 || v.size() == 3)) {
      const double a = v[0] * pi / 180, c = std::cos(a), sn = std::sin(a);
      t = {c, sn, -sn, c, 0, 0};
      if (v.size() == 3) t = compose(compose(Affine{1, 0, 0, 1, v[1], v[2]}, t), Affine{1, 0, 0, 1, -v[1], -v[2]});
    } else if (name == "skewX" && v.size() == 1) t = {1, 0, std::tan(v[0] * pi / 180), 1, 0, 0};
    else if (name == "skewY" && v.size() == 1) t = {1, std::tan(v[0] * pi / 180), 0, 1, 0, 0};
    else throw Error(ErrorCode::parse_error, where + ": unsupported transform '" + name + "'");
    m = compose(m, t);
    pos = close + 1;
  }
  return m;
}

void collect_paths(const tinyxml2::XMLElement* e, std::vector<const tinyxml2::XMLElement*>& out) {
  for (const tinyxml2::XMLElement* c = e->FirstChildElement(); c; c = c->NextSiblingElement()) {
    if (std::string_view(c->Name()) == "path") out.push_back(c);
    collect_paths(c, out);
  }
}

}  // namespace

std::vector<BezierSegment<2>> read_svg_file_path(const std::string& file, const std::string& path_id,
                                                 std::optional<std::size_t> subpath) {
  const std::string text = read_text(file);
  const std::string name = display_name(file);
  tinyxml2::XMLDocument doc;
  if (doc.Parse(text.data(), text.size()) != tinyxml2::XML_SUCCESS)
    throw Error(ErrorCode::parse_error, name + ":" + std::to_string(doc.ErrorLineNum()) + ": not valid XML (" +
                                            doc.ErrorName() + ")");
  const tinyxml2::XMLElement* root = doc.RootElement();
  if (!root || std::string_view(root->Name()) != "svg") throw Error(ErrorCode::parse_error, name + ": not an SVG file");
  std::vector<const tinyxml2::XMLElement*> paths;
  collect_paths(root, paths);
  const tinyxml2::XMLElement* chosen = nullptr;
  std::string ids;
  for (const auto* p : paths) {
    const char* id = p->Attribute("id");
    ids += std::string(ids.empty() ? "" : ", ") + (id ? id : "(no id)");
    if (!path_id.empty() && id && path_id == id) chosen = p;
  }
  if (paths.empty()) throw Error(ErrorCode::parse_error, name + ": the file has no <path> element");
  if (path_id.empty()) {
    if (paths.size() > 1)
      throw Error(ErrorCode::invalid_argument, name + ": the file has " + std::to_string(paths.size()) +
                                                   " paths; choose one with --path-id (" + ids + ")");
    chosen = paths.front();
  }
  if (!chosen) throw Error(ErrorCode::invalid_argument, name + ": no path with id '" + path_id + "' (" + ids + ")");
  const char* d = chosen->Attribute("d");
  if (!d) throw Error(ErrorCode::parse_error, name + ":" + std::to_string(chosen->GetLineNum()) + ": the path has no d attribute");
  const std::string where = name + ":" + std::to_string(chosen->GetLineNum());
  std::vector<BezierSegment<2>> segs = parse_svg_path(d, subpath, where);
  // The transforms of the path and its ancestors, innermost applied first.
  Affine m{1, 0, 0, 1, 0, 0};
  for (const tinyxml2::XMLNode* n = chosen; n; n = n->Parent()) {
    const auto* e = n->ToElement();
    if (!e) break;
    m = compose(parse_transform(e->Attribute("transform"), where), m);
  }
  for (auto& s : segs)
    for (auto& p : s.p) p = transformed(m, p);
  return segs;
}

}  // namespace splinepace::io
