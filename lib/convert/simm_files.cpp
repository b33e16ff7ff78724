/// @file simm_files.cpp
/// Parsers of SIMM joint and muscle files (grammar: ../shared/docs/simm-format.md,
/// sections 2 and 3) into the SIMM-level structures of simm_files.h.

#include "convert/simm_files.h"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <set>

#include <Eigen/Geometry>

#include "convert/simm_lexer.h"

namespace myospace {

const char* const kSimmCurveNames[4] = {"tendon_force_length_curve", "active_force_length_curve",
                                        "passive_force_length_curve", "force_velocity_curve"};

const char* simmFunctionTypeName(SimmFunction::Type type) {
  switch (type) {
    case SimmFunction::Type::NaturalCubic: return "natural cubic spline";
    case SimmFunction::Type::Gcv: return "GCV spline";
    case SimmFunction::Type::Linear: return "linear function";
    case SimmFunction::Type::Step: return "step function";
  }
  return "function";
}

namespace {

std::string baseName(const std::string& path) {
  const size_t slash = path.find_last_of('/');
  return slash == std::string::npos ? path : path.substr(slash + 1);
}

std::vector<std::string> splitBlanks(const std::string& s) {
  std::vector<std::string> words;
  std::string current;
  for (char c : s) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n') {
      if (!current.empty()) words.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  if (!current.empty()) words.push_back(current);
  return words;
}

/// Shared parsing helpers over one lexer.
class Parser {
 public:
  Parser(const SimmPreprocessed& pre, const std::string& path, bool lenient, std::vector<std::string>& warnings)
      : m_lex(pre.lines, path), m_path(path), m_lenient(lenient), m_warnings(warnings) {}

 protected:
  double number(const std::string& element, const std::string& what) {
    const SimmToken t = m_lex.next(what + " (a number)");
    return parseSimmNumber(t.text, t.where, element, what);
  }
  Vec3 vec3(const std::string& element, const std::string& what) {
    Vec3 v;
    for (int i = 0; i < 3; ++i) v[i] = number(element, what);
    return v;
  }
  std::string word(const std::string& what) { return m_lex.next(what).text; }

  /// fN -> N, or -1 if `text` is not f followed by digits.
  static int functionNumber(const std::string& text) {
    if (text.size() < 2 || text[0] != 'f') return -1;
    for (size_t i = 1; i < text.size(); ++i)
      if (!std::isdigit(static_cast<unsigned char>(text[i]))) return -1;
    return std::atoi(text.c_str() + 1);
  }

  /// Consumes words up to and including `end` (blocks ignored for simulation).
  void skipBlock(const std::string& begin, const std::string& end, const SourceLocation& opened,
                 std::map<std::string, int>& ignored) {
    ++ignored[begin];
    while (!m_lex.atEnd()) {
      if (m_lex.next(end).text == end) return;
    }
    throw InputError(opened, "<" + begin + ">", "no \"" + end + "\" before the end of the file");
  }

  /// Parses "fN(GC)" (the text may hold blanks: "f1 ( hip )").
  void parseFunctionOf(std::string text, const SourceLocation& where, const std::string& element,
                       const std::string& what, int& function, std::string& gencoord) {
    std::string compact;
    for (char c : text)
      if (c != ' ' && c != '\t') compact += c;
    const size_t open = compact.find('(');
    const size_t close = compact.find(')');
    if (open == std::string::npos || close == std::string::npos || close < open || close + 1 != compact.size())
      throw InputError(where, element, what + " = \"" + text + "\"; expected fN(gencoord)");
    function = functionNumber(compact.substr(0, open));
    gencoord = compact.substr(open + 1, close - open - 1);
    if (function < 0) throw InputError(where, element, what + " = \"" + text + "\": \"" + compact.substr(0, open) + "\" is not a function name fN");
    if (gencoord.empty()) throw InputError(where, element, what + " = \"" + text + "\": no gencoord between the parentheses");
  }

  /// "(x, y)" pairs up to the word `end`; blanks anywhere.
  void readPairs(const std::string& end, const std::string& element, std::vector<double>& x,
                 std::vector<double>& y, const SourceLocation& opened) {
    // gather the text with where each character came from
    std::string text;
    std::vector<SourceLocation> origin;
    for (;;) {
      if (m_lex.atEnd())
        throw InputError(opened, element, "no \"" + end + "\" before the end of the file");
      if (m_lex.peek() == end) {
        m_lex.next(end);
        break;
      }
      const SimmToken t = m_lex.next("(x, y) or " + end);
      text += t.text + " ";
      origin.insert(origin.end(), t.text.size() + 1, t.where);
    }
    size_t i = 0;
    auto skip = [&] {
      while (i < text.size() && text[i] == ' ') ++i;
    };
    while (true) {
      skip();
      if (i >= text.size()) break;
      const SourceLocation where = origin[i];
      if (text[i] != '(')
        throw InputError(where, element, "expected \"(x, y)\", got \"" + text.substr(i, text.find(' ', i) - i) + "\"");
      const size_t close = text.find(')', i);
      if (close == std::string::npos) throw InputError(where, element, "\"(\" without \")\" before " + end);
      const std::string inside = text.substr(i + 1, close - i - 1);
      const size_t comma = inside.find(',');
      if (comma == std::string::npos) throw InputError(where, element, "point \"(" + inside + ")\" has no comma");
      std::string xs, ys;
      for (char c : inside.substr(0, comma))
        if (c != ' ') xs += c;
      for (char c : inside.substr(comma + 1))
        if (c != ' ') ys += c;
      x.push_back(parseSimmNumber(xs, where, element, "x"));
      y.push_back(parseSimmNumber(ys, where, element, "y"));
      i = close + 1;
    }
  }

  SimmFunction readFunction(const std::string& begin, const SourceLocation& where) {
    static const std::map<std::string, std::pair<std::string, SimmFunction::Type>> kinds = {
        {"beginfunction", {"endfunction", SimmFunction::Type::NaturalCubic}},
        {"beginnaturalcubicspline", {"endnaturalcubicspline", SimmFunction::Type::NaturalCubic}},
        {"begingcvspline", {"endgcvspline", SimmFunction::Type::Gcv}},
        {"beginlinearfunction", {"endlinearfunction", SimmFunction::Type::Linear}},
        {"beginstepfunction", {"endstepfunction", SimmFunction::Type::Step}}};
    const auto& kind = kinds.at(begin);
    const SimmToken name = m_lex.next("function name fN after " + begin);
    SimmFunction f;
    f.number = functionNumber(name.text);
    f.type = kind.second;
    f.where = name.where;
    const std::string element = simmElement("function", name.text);
    if (f.number < 0) throw InputError(name.where, "<" + begin + ">", "function name \"" + name.text + "\" is not f followed by a number");
    readPairs(kind.first, element, f.x, f.y, where);
    if (f.x.size() < 2)
      throw InputError(f.where, element, std::to_string(f.x.size()) + " point(s); a function needs at least 2");
    for (size_t k = 1; k < f.x.size(); ++k) {
      const bool ok = f.type == SimmFunction::Type::NaturalCubic ? f.x[k] >= f.x[k - 1] : f.x[k] > f.x[k - 1];
      if (!ok)
        throw InputError(f.where, element,
                         "x values must increase: x[" + std::to_string(k) + "] = " + detail::formatNumber(f.x[k]) +
                             " after " + detail::formatNumber(f.x[k - 1]));
    }
    if (f.type == SimmFunction::Type::Gcv && f.x.size() < 6)
      throw InputError(f.where, element, "a GCV spline needs at least 6 points, got " + std::to_string(f.x.size()));
    return f;
  }

  void addFunction(std::map<int, SimmFunction>& functions, SimmFunction f, std::vector<std::string>& notes) {
    const auto it = functions.find(f.number);
    if (it != functions.end())
      notes.push_back(f.where.prefix() + "function f" + std::to_string(f.number) + " redefined (replaces " +
                      it->second.where.prefix() + "...), as SIMM does");
    functions[f.number] = std::move(f);
  }

  /// Unknown keyword: an error, or (lenient) a warning and the rest of the line skipped.
  void unknown(const SimmToken& t, const std::string& element, const std::string& context) {
    const std::string message = "unknown keyword \"" + t.text + "\" " + context;
    if (!m_lenient) throw InputError(t.where, element, message);
    m_warnings.push_back(t.where.prefix() + element + ": " + message + "; skipped the rest of the line");
    m_lex.skipLine();
  }

  SimmLexer m_lex;
  std::string m_path;
  bool m_lenient;
  std::vector<std::string>& m_warnings;
};

// ---------------------------------------------------------------------------------------
class JointFileParser : public Parser {
 public:
  JointFileParser(SimmJointFile& file, bool lenient, std::vector<std::string>& warnings)
      : Parser(file.preprocessed, file.path, lenient, warnings), m_file(file) {}

  void parse() {
    static const std::set<std::string> kLineKeywords = {
        "bone_path", "motion_file", "read_script_file", "write_script_file", "crosshair_visibility",
        "muscle_point_visibility", "shadow_visibility", "loop_tolerance", "loop_weight", "constraint_tolerance",
        "solver_accuracy", "solver_max_iterations", "solver_method", "solver_joint_limits", "solver_orient_body",
        "solver_fg_contact", "inverse_kinematics_solver", "IK_solver", "MV_gear", "motion_speed",
        "marker_visibility", "marker_radius", "masscenter_visibility", "inertia_visibility", "background_color",
        "rotation_axes_color", "segment_axes_color", "vertex_label_color", "crosshairs_color", "window_position",
        "window_size", "no_trackball", "HTR_translation_units"};
    static const std::map<std::string, std::string> kIgnoredBlocks = {
        {"beginmaterial", "endmaterial"},   {"beginworldobject", "endworldobject"},
        {"beginmotionobject", "endmotionobject"}, {"beginview", "endview"},
        {"begincamera", "endcamera"},       {"begincontact", "endcontact"},
        {"begindeformity", "enddeformity"}, {"beginpose", "endpose"},
        {"beginligament", "endligament"},   {"beginmusclesurface", "endmusclesurface"},
        {"begincontactpair", "endcontactpair"}};
    const std::string element = "<" + baseName(m_path) + ">";
    while (!m_lex.atEnd()) {
      const SimmToken t = m_lex.next("a keyword");
      const std::string& k = t.text;
      if (k[0] == '#') {
        m_lex.skipLine();
      } else if (k == "name") {
        m_file.name = m_lex.restOfLine();
      } else if (k == "length_units" || k == "translation_units") {
        m_file.length_units = word("length units");
        m_file.length_units_where = t.where;
      } else if (k == "force_units") {
        m_file.force_units = word("force units");
      } else if (k == "gravity") {
        m_file.gravity = word("gravity direction");
        m_file.gravity_where = t.where;
      } else if (k == "muscle_file") {
        m_file.muscle_file = m_lex.restOfLine();
      } else if (kLineKeywords.count(k)) {
        ++m_file.ignored[k];
        m_lex.skipLine();
      } else if (k == "beginsegment") {
        segment(t);
      } else if (k == "begingencoord") {
        gencoord(t);
      } else if (k == "beginjoint") {
        joint(t);
      } else if (k == "beginfunction" || k == "beginnaturalcubicspline" || k == "begingcvspline" ||
                 k == "beginlinearfunction" || k == "beginstepfunction") {
        addFunction(m_file.functions, readFunction(k, t.where), m_file.notes);
      } else if (k == "beginwrapobject") {
        wrapObject(t);
      } else if (k == "beginconstraintobject") {
        const SimmToken name = m_lex.next("constraint object name");
        m_file.constraint_objects.emplace_back(name.text, name.where);
        skipBlock(k, "endconstraintobject", t.where, m_file.ignored);
      } else if (kIgnoredBlocks.count(k)) {
        skipBlock(k, kIgnoredBlocks.at(k), t.where, m_file.ignored);
      } else {
        unknown(t, element, "at the top level of a joint file");
      }
    }
  }

 private:
  void segment(const SimmToken& begin) {
    SimmSegment s;
    const SimmToken name = m_lex.next("segment name");
    s.name = name.text;
    s.where = name.where;
    const std::string e = simmElement("segment", s.name);
    static const std::set<std::string> kLineKeywords = {
        "bone", "scale", "material", "drawmode", "shadow", "shadowcolor", "axes", "axes_length", "show_axes",
        "show_masscenter", "show_inertia", "force_matte", "pts_file", "htr_o", "htr_x", "htr_y", "gait_scale",
        "mocap_segment", "mocap_scale_to_segment", "mocap_adjustment_xform", "lengthstart", "lengthend", "deform"};
    for (;;) {
      const SimmToken t = m_lex.next("a segment keyword or endsegment (segment started at " + begin.where.prefix() + "...)");
      const std::string& k = t.text;
      if (k == "endsegment") break;
      if (k[0] == '#') {
        m_lex.skipLine();
      } else if (k == "mass") {
        s.mass = number(e, "mass");
        s.mass_given = true;
      } else if (k == "masscenter") {
        s.mass_center = vec3(e, "masscenter");
      } else if (k == "inertia") {
        for (int r = 0; r < 3; ++r)
          for (int c = 0; c < 3; ++c) s.inertia(r, c) = number(e, "inertia");
      } else if (k == "marker") {
        marker(t, s, e);
      } else if (k == "beginfiles") {
        skipBlock(k, "endfiles", t.where, m_file.ignored);
      } else if (k == "begingroups") {
        skipBlock(k, "endgroups", t.where, m_file.ignored);
      } else if (k == "begindeform") {
        skipBlock(k, "enddeform", t.where, m_file.ignored);
      } else if (kLineKeywords.count(k)) {
        ++m_file.ignored[k];
        m_lex.skipLine();
      } else {
        unknown(t, e, "in a segment");
      }
    }
    for (const SimmSegment& other : m_file.segments)
      if (other.name == s.name)
        throw InputError(s.where, e, "segment defined twice (first at " + other.where.prefix() + "...)");
    m_file.segments.push_back(std::move(s));
  }

  void marker(const SimmToken& t, SimmSegment& s, const std::string& e) {
    // NAME<TAB>x y z weight [fixed] [visible|invisible|hidden]; the name ends at a TAB
    const std::string line = m_lex.restOfLine();
    SimmMarker m;
    m.where = t.where;
    std::string rest;
    const size_t tab = line.find('\t');
    if (tab != std::string::npos) {
      m.name = line.substr(0, tab);
      while (!m.name.empty() && m.name.back() == ' ') m.name.pop_back();
      rest = line.substr(tab + 1);
    } else {
      const std::vector<std::string> words = splitBlanks(line);
      if (!words.empty()) m.name = words[0];
      rest = line.substr(std::min(line.size(), m.name.size()));
    }
    if (m.name.empty()) throw InputError(t.where, e, "marker without a name");
    const std::vector<std::string> words = splitBlanks(rest);
    const std::string me = simmElement("marker", m.name);
    if (words.size() < 4)
      throw InputError(t.where, me, "needs x y z weight, got \"" + rest + "\"");
    for (int i = 0; i < 3; ++i) m.location[i] = parseSimmNumber(words[i], t.where, me, "location");
    m.weight = parseSimmNumber(words[3], t.where, me, "weight");
    for (size_t i = 4; i < words.size(); ++i) {
      if (words[i] == "fixed") m.fixed = true;
      else if (words[i] == "visible" || words[i] == "invisible" || words[i] == "hidden") continue;
      else throw InputError(t.where, me, "unexpected \"" + words[i] + "\" after the weight");
    }
    s.markers.push_back(std::move(m));
  }

  void gencoord(const SimmToken& begin) {
    SimmGencoord g;
    const SimmToken name = m_lex.next("gencoord name");
    g.name = name.text;
    g.where = name.where;
    const std::string e = simmElement("gencoord", g.name);
    for (;;) {
      const SimmToken t = m_lex.next("a gencoord keyword or endgencoord (gencoord started at " + begin.where.prefix() + "...)");
      const std::string& k = t.text;
      if (k == "endgencoord") break;
      if (k[0] == '#') {
        m_lex.skipLine();
      } else if (k == "range") {
        double a = number(e, "range"), b = number(e, "range");
        g.range_min = std::min(a, b);
        g.range_max = std::max(a, b);
        g.range_given = true;
      } else if (k == "default_value") {
        g.default_value = number(e, "default_value");
      } else if (k == "clamped") {
        const SimmToken v = m_lex.next("yes/no");
        g.clamped = parseSimmBool(v.text, v.where, e, "clamped");
      } else if (k == "unclamped") {
        g.clamped = false;
      } else if (k == "locked") {
        const SimmToken v = m_lex.next("yes/no");
        g.locked = parseSimmBool(v.text, v.where, e, "locked");
      } else if (k == "wrap") {
        g.wrap = true;
      } else if (k == "tolerance") {
        g.tolerance = number(e, "tolerance");
      } else if (k == "pd_stiffness" || k == "PD_stiffness") {
        g.pd_stiffness = number(e, "pd_stiffness");
      } else if (k == "restraint" || k == "minrestraint" || k == "maxrestraint") {
        const SimmToken f = m_lex.next("restraint function fN");
        g.restraints.emplace_back(k + " " + f.text, t.where);
      } else if (k == "active" || k == "visible") {
        const SimmToken v = m_lex.next("yes/no");
        parseSimmBool(v.text, v.where, e, k);
      } else if (k == "keys" || k == "mocap_value") {
        ++m_file.ignored[k];
        m_lex.skipLine();
      } else if (k == "mocap_adjust") {
        number(e, k);
      } else if (k == "begingroups") {
        skipBlock(k, "endgroups", t.where, m_file.ignored);
      } else {
        unknown(t, e, "in a gencoord");
      }
    }
    if (!g.range_given) throw InputError(g.where, e, "range not specified (SIMM requires it)");
    for (const SimmGencoord& other : m_file.gencoords)
      if (other.name == g.name)
        throw InputError(g.where, e, "gencoord defined twice (first at " + other.where.prefix() + "...)");
    m_file.gencoords.push_back(std::move(g));
  }

  void joint(const SimmToken& begin) {
    SimmJoint j;
    const SimmToken name = m_lex.next("joint name");
    j.name = name.text;
    j.where = name.where;
    const std::string e = simmElement("joint", j.name);
    if (name.text.find('(') != std::string::npos)
      throw InputError(name.where, "<beginjoint>",
                       "\"" + name.text + "\": the SIMM 1.x form beginjoint (SEG1,SEG2) is not supported; use the "
                       "SIMM 4 grammar (beginjoint NAME, segments SEG1 SEG2)");
    static const char* kDofs[6] = {"tx", "ty", "tz", "r1", "r2", "r3"};
    bool segments_given = false;
    for (;;) {
      const SimmToken t = m_lex.next("a joint keyword or endjoint (joint started at " + begin.where.prefix() + "...)");
      const std::string& k = t.text;
      if (k == "endjoint") break;
      int dof = -1;
      for (int d = 0; d < 6; ++d)
        if (k == kDofs[d]) dof = d;
      if (k[0] == '#') {
        m_lex.skipLine();
      } else if (k == "segments") {
        j.parent = word("parent segment");
        j.child = word("child segment");
        segments_given = true;
      } else if (k == "order") {
        j.order_where = t.where;
        std::set<int> seen;
        for (int i = 0; i < 4; ++i) {
          const SimmToken o = m_lex.next("order entry (t, r1, r2 or r3)");
          int code = -1;
          if (o.text == "t") code = 0;
          else if (o.text == "r1") code = 1;
          else if (o.text == "r2") code = 2;
          else if (o.text == "r3") code = 3;
          if (code < 0 || !seen.insert(code).second)
            throw InputError(o.where, e,
                             "order entry \"" + o.text + "\": order must be a permutation of t r1 r2 r3");
          j.order[i] = code;
        }
      } else if (k == "axis1" || k == "axis2" || k == "axis3") {
        const int a = k[4] - '1';
        j.axes[a] = vec3(e, k);
        j.axis_given[a] = true;
        j.axis_where[a] = t.where;
      } else if (dof >= 0) {
        SimmDof& d = j.dofs[dof];
        if (d.given) throw InputError(t.where, e, std::string("dof ") + kDofs[dof] + " given twice");
        d.given = true;
        d.where = t.where;
        const SimmToken form = m_lex.next(std::string("constant or function after ") + kDofs[dof]);
        if (form.text == "constant") {
          d.constant = number(e, kDofs[dof]);
        } else if (form.text == "function") {
          std::string text;
          while (text.find(')') == std::string::npos) text += m_lex.next("fN(gencoord)").text;
          d.is_function = true;
          parseFunctionOf(text, form.where, e, kDofs[dof], d.function, d.gencoord);
        } else {
          char* end = nullptr;
          std::strtod(form.text.c_str(), &end);
          const bool legacy = end != form.text.c_str() && *end == '\0';
          throw InputError(form.where, e,
                           std::string("dof ") + kDofs[dof] + ": \"" + form.text + "\" is not a dof kind (\"constant V\" or " +
                               "\"function fN(gencoord)\")" +
                               (legacy ? "; the SIMM 1.x sum-of-terms form is not supported" : ""));
        }
      } else if (k == "loopjoint") {
        ++m_file.ignored[k];
      } else if (k == "show" || k == "type" || k == "mocap_segment") {
        ++m_file.ignored[k];
        m_lex.skipLine();
      } else if (k == "pretransform") {
        throw InputError(t.where, e, "\"pretransform\" (a SIMM testing feature) is not supported");
      } else {
        unknown(t, e, "in a joint");
      }
    }
    if (!segments_given) throw InputError(j.where, e, "no \"segments PARENT CHILD\"");
    for (int d = 0; d < 6; ++d)
      if (!j.dofs[d].given)
        throw InputError(j.where, e, std::string("incomplete definition of joint: dof ") + kDofs[d] +
                                         " is missing (SIMM requires all of tx ty tz r1 r2 r3)");
    for (const SimmJoint& other : m_file.joints)
      if (other.name == j.name)
        throw InputError(j.where, e, "joint defined twice (first at " + other.where.prefix() + "...)");
    m_file.joints.push_back(std::move(j));
  }

  void wrapObject(const SimmToken& begin) {
    SimmWrapObject w;
    const SimmToken name = m_lex.next("wrap object name");
    w.name = name.text;
    w.where = name.where;
    const std::string e = simmElement("wrapobject", w.name);
    Vec3 axis = Vec3::UnitX();
    double axis_angle = 0;  // radians (SIMM reads rotationangle as radians)
    bool axis_rotation = false;
    for (;;) {
      const SimmToken t = m_lex.next("a wrap object keyword or endwrapobject (started at " + begin.where.prefix() + "...)");
      const std::string& k = t.text;
      if (k == "endwrapobject") break;
      if (k[0] == '#') {
        m_lex.skipLine();
      } else if (k == "wraptype") {
        const SimmToken v = m_lex.next("wrap type");
        w.type = v.text;
        if (w.type != "sphere" && w.type != "cylinder" && w.type != "ellipsoid" && w.type != "torus")
          throw InputError(v.where, e, "wraptype = \"" + w.type + "\"; must be sphere, cylinder, ellipsoid or torus");
      } else if (k == "segment") {
        w.segment = word("segment name");
      } else if (k == "radius") {
        // the number of values depends on the type: read what is on the line
        for (const std::string& v : splitBlanks(m_lex.restOfLine())) w.radius.push_back(parseSimmNumber(v, t.where, e, "radius"));
        if (w.radius.empty() || w.radius.size() > 3) throw InputError(t.where, e, "radius needs 1 to 3 numbers");
      } else if (k == "height") {
        w.height = number(e, "height");
      } else if (k == "translation" || k == "translate") {
        w.translation = vec3(e, k);
      } else if (k == "xyz_body_rotation" || k == "xyz_space_rotation") {
        const Vec3 a = vec3(e, k) * (kPi / 180.0);
        const Eigen::Matrix3d rx = Eigen::AngleAxisd(a[0], Vec3::UnitX()).toRotationMatrix();
        const Eigen::Matrix3d ry = Eigen::AngleAxisd(a[1], Vec3::UnitY()).toRotationMatrix();
        const Eigen::Matrix3d rz = Eigen::AngleAxisd(a[2], Vec3::UnitZ()).toRotationMatrix();
        // body-fixed X then Y then Z, or space-fixed X, Y, Z (= body-fixed Z, Y, X)
        w.rotation = k == "xyz_body_rotation" ? Eigen::Matrix3d(rx * ry * rz) : Eigen::Matrix3d(rz * ry * rx);
      } else if (k == "rotationaxis") {
        axis = vec3(e, k);
        axis_rotation = true;
      } else if (k == "rotationangle") {
        axis_angle = number(e, k);
        axis_rotation = true;
      } else if (k == "rotation") {
        throw InputError(t.where, e, "\"rotation\" is obsolete SIMM syntax (SIMM refuses it); use xyz_body_rotation");
      } else if (k == "quadrant") {
        const SimmToken v = m_lex.next("quadrant");
        std::string q = v.text;
        if (q == "x" || q == "+x" || q == "y" || q == "+y" || q == "z" || q == "+z") q = q[0] == '+' ? q : "+" + q;
        else if (q == "none" || q == "full" || q == "all") q = "all";
        else if (q != "-x" && q != "-y" && q != "-z")
          throw InputError(v.where, e, "quadrant = \"" + v.text + "\"; must be x, -x, y, -y, z, -z, none or full");
        w.quadrant = q;
      } else if (k == "wrapmethod") {
        w.method = word("wrap method");
      } else if (k == "active") {
        const SimmToken v = m_lex.next("yes/no");
        w.active = parseSimmBool(v.text, v.where, e, "active");
      } else if (k == "visible" || k == "show_wrap_pts") {
        word(k + " value");
      } else {
        unknown(t, e, "in a wrap object");
      }
    }
    if (axis_rotation) {
      if (!(axis.norm() > 0)) throw InputError(w.where, e, "rotationaxis has no direction");
      w.rotation = Eigen::AngleAxisd(axis_angle, axis.normalized()).toRotationMatrix();
    }
    m_file.wrap_objects.push_back(std::move(w));
  }

  SimmJointFile& m_file;
};

// ---------------------------------------------------------------------------------------
class MuscleFileParser : public Parser {
 public:
  MuscleFileParser(SimmMuscleFile& file, bool lenient, std::vector<std::string>& warnings)
      : Parser(file.preprocessed, file.path, lenient, warnings), m_file(file) {}

  void parse() {
    const std::string element = "<" + baseName(m_path) + ">";
    while (!m_lex.atEnd()) {
      const SimmToken t = m_lex.next("a keyword");
      const std::string& k = t.text;
      if (k[0] == '#') {
        m_lex.skipLine();
      } else if (k == "begindynamicparameters") {
        if (!m_file.muscles.empty() || m_file.default_muscle)
          throw InputError(t.where, element, "begindynamicparameters must come before the default muscle and all muscles");
        for (;;) {
          const SimmToken p = m_lex.next("dynamic parameter name or enddynamicparameters");
          if (p.text == "enddynamicparameters") break;
          m_file.dynamic_parameters.push_back(p.text);
        }
      } else if (k == "beginmuscle") {
        muscle(t);
      } else if (k == "beginfunction" || k == "beginnaturalcubicspline" || k == "begingcvspline" ||
                 k == "beginlinearfunction" || k == "beginstepfunction") {
        addFunction(m_file.functions, readFunction(k, t.where), m_file.notes);
      } else if (k == "beginligament") {
        skipBlock(k, "endligament", t.where, m_file.ignored);
      } else if (k == "beginmusclesurface") {
        skipBlock(k, "endmusclesurface", t.where, m_file.ignored);
      } else {
        unknown(t, element, "at the top level of a muscle file");
      }
    }
  }

 private:
  void muscle(const SimmToken& begin) {
    SimmMuscle m;
    const SimmToken name = m_lex.next("muscle name");
    m.name = name.text;
    m.where = name.where;
    const std::string e = simmElement("muscle", m.name);
    const bool is_default = m.name == "defaultmuscle";
    static const std::map<std::string, std::pair<std::string, int>> kInlineCurves = {
        {"begintendonforcelengthcurve", {"endtendonforcelengthcurve", 0}},
        {"beginactiveforcelengthcurve", {"endactiveforcelengthcurve", 1}},
        {"beginpassiveforcelengthcurve", {"endpassiveforcelengthcurve", 2}},
        {"beginforcevelocitycurve", {"endforcevelocitycurve", 3}}};
    for (;;) {
      const SimmToken t = m_lex.next("a muscle keyword or endmuscle (muscle started at " + begin.where.prefix() + "...)");
      const std::string& k = t.text;
      if (k == "endmuscle") break;
      int curve_reference = -1;
      for (int c = 0; c < 4; ++c)
        if (k == kSimmCurveNames[c]) curve_reference = c;
      auto value = [&](SimmValue& v, const char* what) {
        v.value = number(e, what);
        v.given = true;
        v.where = t.where;
      };
      if (k[0] == '#') {
        m_lex.skipLine();
      } else if (k == "beginpoints") {
        points(m, e, t.where, is_default);
      } else if (k == "begingroups") {
        for (;;) {
          const SimmToken g = m_lex.next("group name or endgroups");
          if (g.text == "endgroups") break;
          m.groups.push_back(g.text);
        }
      } else if (k == "max_force") {
        value(m.max_force, "max_force");
      } else if (k == "optimal_fiber_length") {
        value(m.optimal_fiber_length, "optimal_fiber_length");
      } else if (k == "tendon_slack_length") {
        value(m.tendon_slack_length, "tendon_slack_length");
      } else if (k == "pennation_angle") {
        value(m.pennation_angle, "pennation_angle");
      } else if (k == "max_contraction_velocity") {
        value(m.max_contraction_velocity, "max_contraction_velocity");
      } else if (k == "muscle_model") {
        value(m.muscle_model, "muscle_model");
      } else if (curve_reference >= 0) {
        const SimmToken f = m_lex.next("function fN");
        SimmCurve& c = m.curves[curve_reference];
        c = SimmCurve{};
        c.given = true;
        c.function = functionNumber(f.text);
        c.where = f.where;
        if (c.function < 0) throw InputError(f.where, e, k + " = \"" + f.text + "\" is not a function name fN");
      } else if (kInlineCurves.count(k)) {
        const auto& info = kInlineCurves.at(k);
        SimmCurve& c = m.curves[info.second];
        c = SimmCurve{};
        c.given = true;
        c.where = t.where;
        readPairs(info.first, e, c.x, c.y, t.where);
        if (c.x.size() < 2) throw InputError(t.where, e, k + ": a curve needs at least 2 points");
      } else if (k == "wrapobject") {
        wrap(m, t, e);
      } else if (k == "wrapobjects") {
        throw InputError(t.where, e, "\"wrapobjects\" is obsolete SIMM syntax (SIMM refuses it too); use one \"wrapobject NAME\" line per object");
      } else if (k == "excitation") {
        m.has_excitation = true;
        m_lex.skipLine();
      } else if (k == "beginexcitation") {
        m.has_excitation = true;
        skipBlock(k, "endexcitation", t.where, m_file.ignored);
      } else if (k == "excitation_format" || k == "min_material" || k == "max_material" || k == "visible" ||
                 k == "output") {
        ++m_file.ignored[k];
        word(k + " value");
      } else if (k == "activation" || k == "min_thickness" || k == "max_thickness") {
        ++m_file.ignored[k];
        number(e, k);
      } else if (std::find(m_file.dynamic_parameters.begin(), m_file.dynamic_parameters.end(), k) !=
                 m_file.dynamic_parameters.end()) {
        value(m.dynamic[k], k.c_str());
      } else {
        unknown(t, e, "in a muscle (not a muscle keyword nor a declared dynamic parameter)");
      }
    }
    if (is_default) {
      if (m_file.default_muscle || !m_file.muscles.empty()) {
        const std::string message = "a default muscle must come first and only once";
        if (!m_lenient) throw InputError(m.where, e, message);
        m_warnings.push_back(m.where.prefix() + e + ": " + message + "; ignored, as SIMM does");
        return;
      }
      m_file.default_muscle = std::move(m);
      return;
    }
    m_file.muscles.push_back(std::move(m));
  }

  void points(SimmMuscle& m, const std::string& e, const SourceLocation& opened, bool is_default) {
    for (;;) {
      if (m_lex.atEnd()) throw InputError(opened, e, "beginpoints without endpoints before the end of the file");
      const SimmToken line = m_lex.nextLine("a path point or endpoints");
      std::vector<std::string> words = splitBlanks(line.text);
      if (words.empty()) continue;
      if (words[0] == "endpoints") {
        if (words.size() > 1) throw InputError(line.where, e, "unexpected \"" + words[1] + "\" after endpoints");
        return;
      }
      if (words[0][0] == '#') continue;
      if (is_default) continue;  // SIMM skips the default muscle's points
      SimmPathPoint p;
      p.where = line.where;
      const std::string pe = e;
      if (words.size() < 5)
        throw InputError(line.where, pe,
                         "path point \"" + line.text + "\": expected X Y Z segment SEGMENT [range GC (lo, hi)]");
      static const char* kAxes[3] = {"x", "y", "z"};
      for (int a = 0; a < 3; ++a) {
        SimmDof& c = p.coordinates[a];
        c.given = true;
        c.where = line.where;
        if (!words[a].empty() && words[a][0] == 'f' && words[a].find('(') != std::string::npos) {
          c.is_function = true;
          parseFunctionOf(words[a], line.where, pe, std::string("path point ") + kAxes[a], c.function, c.gencoord);
        } else {
          c.constant = parseSimmNumber(words[a], line.where, pe, std::string("path point ") + kAxes[a]);
        }
      }
      // words[3] is "segment" (SIMM does not check its spelling)
      p.segment = words[4];
      if (words.size() > 5) {
        std::string rest;
        for (size_t i = 5; i < words.size(); ++i) rest += words[i] + " ";
        for (char& c : rest)
          if (c == '(' || c == ')' || c == ',') c = ' ';
        std::vector<std::string> r = splitBlanks(rest);
        size_t i = 0;
        if (r[0] == "ranges") {
          if (r.size() < 2 || r[1] != "1")
            throw InputError(line.where, pe,
                             "path point \"" + line.text + "\": \"ranges N\" must be 1 (a via point has one range)");
          i = 2;
        } else if (r[0] == "range") {
          i = 1;
        } else {
          throw InputError(line.where, pe, "path point \"" + line.text + "\": unexpected \"" + r[0] + "\" after the segment");
        }
        if (r.size() != i + 3)
          throw InputError(line.where, pe, "path point \"" + line.text + "\": expected range GC (lo, hi)");
        p.via = true;
        p.range_gencoord = r[i];
        const double lo = parseSimmNumber(r[i + 1], line.where, pe, "range");
        const double hi = parseSimmNumber(r[i + 2], line.where, pe, "range");
        p.range_min = std::min(lo, hi);
        p.range_max = std::max(lo, hi);
      }
      m.points.push_back(std::move(p));
    }
  }

  void wrap(SimmMuscle& m, const SimmToken& t, const std::string& e) {
    const std::vector<std::string> words = splitBlanks(m_lex.restOfLine());
    if (words.empty()) throw InputError(t.where, e, "wrapobject without a name");
    SimmWrapReference w;
    w.name = words[0];
    w.where = t.where;
    for (size_t i = 1; i < words.size(); ++i) {
      if (words[i] == "hybrid" || words[i] == "midpoint" || words[i] == "axial") {
        w.method = words[i];
      } else if (words[i] == "range" && i + 2 < words.size()) {
        w.range_start = static_cast<int>(parseSimmNumber(words[i + 1], t.where, e, "wrapobject range"));
        w.range_end = static_cast<int>(parseSimmNumber(words[i + 2], t.where, e, "wrapobject range"));
        i += 2;
      } else {
        throw InputError(t.where, e, "wrapobject " + w.name + ": unexpected \"" + words[i] + "\"");
      }
    }
    m.wraps.push_back(std::move(w));
  }

  SimmMuscleFile& m_file;
};

}  // namespace

SimmJointFile readSimmJointFile(const std::string& path, bool lenient, std::vector<std::string>& warnings,
                                const SimmPreprocessorOptions& options) {
  SimmJointFile file;
  file.path = path;
  file.preprocessed = preprocessSimmFile(path, options);
  JointFileParser(file, lenient, warnings).parse();
  return file;
}

SimmMuscleFile readSimmMuscleFile(const std::string& path, bool lenient, std::vector<std::string>& warnings,
                                  const SimmPreprocessorOptions& options) {
  SimmMuscleFile file;
  file.path = path;
  file.preprocessed = preprocessSimmFile(path, options);
  MuscleFileParser(file, lenient, warnings).parse();
  return file;
}

}  // namespace myospace
