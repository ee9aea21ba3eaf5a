#include <minder/core/detect/params.hpp>

#include <array>
#include <utility>

namespace minder::core {

namespace {

constexpr std::array<std::pair<DetectorMethod, std::string_view>, 5> kMethods{{
    {DetectorMethod::haar, "haar"},
    {DetectorMethod::skin, "skin"},
    {DetectorMethod::dnn, "dnn"},
    {DetectorMethod::hog, "hog"},
    {DetectorMethod::fused, "fused"},
}};

constexpr std::array<std::pair<HaarGrouping, std::string_view>, 2> kGroupings{{
    {HaarGrouping::opencv, "opencv"},
    {HaarGrouping::paper, "paper"},
}};

template <class E, std::size_t N>
std::string_view name_of(const std::array<std::pair<E, std::string_view>, N>& table, E value) {
  for (const auto& [e, n] : table)
    if (e == value) return n;
  return "unknown";
}

template <class E, std::size_t N>
std::optional<E> value_of(const std::array<std::pair<E, std::string_view>, N>& table,
                          std::string_view name) {
  for (const auto& [e, n] : table)
    if (n == name) return e;
  return std::nullopt;
}

}  // namespace

std::string_view to_string(DetectorMethod method) { return name_of(kMethods, method); }
std::optional<DetectorMethod> detector_method_from_string(std::string_view name) {
  return value_of(kMethods, name);
}
std::string_view to_string(HaarGrouping grouping) { return name_of(kGroupings, grouping); }
std::optional<HaarGrouping> haar_grouping_from_string(std::string_view name) {
  return value_of(kGroupings, name);
}

}  // namespace minder::core
