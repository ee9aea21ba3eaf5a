#include <minder/core/recognize/params.hpp>

namespace minder::core::recognize {

std::optional<Method> parse_method(std::string_view s) {
  if (s == "dcv") return Method::dcv;
  if (s == "eigen") return Method::eigen;
  if (s == "fisher") return Method::fisher;
  if (s == "lbph") return Method::lbph;
  return std::nullopt;
}

std::string_view to_string(Method m) {
  switch (m) {
    case Method::dcv: return "dcv";
    case Method::eigen: return "eigen";
    case Method::fisher: return "fisher";
    case Method::lbph: return "lbph";
  }
  return "dcv";
}

std::optional<FeatureKind> parse_feature_kind(std::string_view s) {
  if (s == "pixels") return FeatureKind::pixels;
  if (s == "lbp") return FeatureKind::lbp;
  return std::nullopt;
}

std::string_view to_string(FeatureKind k) { return k == FeatureKind::lbp ? "lbp" : "pixels"; }

}  // namespace minder::core::recognize
