// The XML document of a case with its source text, so that every error can name the file, the
// line and column, the element and the attribute. Attribute values starting with '#' are GenCase
// expressions (expression.hpp). Private to the case reader.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pugixml.hpp>

#include "wavetank/solver/case/case.hpp"
#include "wavetank/solver/case/expression.hpp"

namespace wavetank::solver::detail {

class XmlSource {
 public:
  /// Parses `text`; `name` is what error messages call the file. A malformed document throws
  /// std::runtime_error with the line and column of pugixml's error.
  XmlSource(std::string text, std::string name);

  pugi::xml_node root() const { return doc_.document_element(); }
  const std::string& name() const { return name_; }
  const std::string& text() const { return text_; }

  /// "FILE:LINE:COL: <elem>" and "FILE:LINE:COL: <elem> attribute 'a'".
  std::string where(pugi::xml_node n) const;
  std::string where(pugi::xml_node n, const char* attr) const;
  [[noreturn]] void fail(pugi::xml_node n, const std::string& what) const;
  [[noreturn]] void fail(pugi::xml_node n, const char* attr, const std::string& what) const;

  /// A required child element; its absence is an error naming the parent.
  pugi::xml_node child(pugi::xml_node n, const char* name) const;
  /// A required attribute as text.
  std::string text(pugi::xml_node n, const char* attr) const;
  /// A number (plain or "#expression"); required unless a default is given.
  double number(pugi::xml_node n, const char* attr, const ExpressionVars& vars) const;
  std::optional<double> opt_number(pugi::xml_node n, const char* attr,
                                   const ExpressionVars& vars) const;
  /// An integer-valued number (DualSPHysics codes); a fraction is an error.
  int integer(pugi::xml_node n, const char* attr, const ExpressionVars& vars) const;
  /// true/false/1/0 (case-insensitive).
  bool boolean(pugi::xml_node n, const char* attr, bool def) const;
  /// x, y, z attributes; a missing one takes `def` when given, else is an error.
  Vec3 vec3(pugi::xml_node n, const ExpressionVars& vars,
            std::optional<Vec3> def = std::nullopt) const;
  /// Evaluates a number given as text (the value of attribute `attr` of n).
  double eval(pugi::xml_node n, const char* attr, const std::string& value,
              const ExpressionVars& vars) const;

  /// 1-based line and column of a node, or of an attribute of it.
  std::pair<int, int> position(pugi::xml_node n, const char* attr = nullptr) const;

 private:
  std::string text_;
  std::string name_;
  pugi::xml_document doc_;
  std::vector<std::size_t> line_starts_;
  std::pair<int, int> line_col(std::size_t offset) const;
};

/// Element names that GenCase/DualSPHysics treat as comments (leading '_') or disabled
/// (active="false"|"0").
bool is_comment(pugi::xml_node n);

}  // namespace wavetank::solver::detail
