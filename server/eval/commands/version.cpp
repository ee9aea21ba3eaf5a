// `minder-eval version`: the build's version and library versions, as one JSON object.
#include <minder/eval/command.hpp>

#include <opencv2/core/version.hpp>

#include <boost/version.hpp>

namespace {

const minder::eval::Registration kVersion{{
    "version",
    "(no options)",
    {},
    {},
    [](const minder::eval::Args&) -> nlohmann::json {
      return {{"minder", MINDER_VERSION},
              {"opencv", CV_VERSION},
              {"boost", BOOST_LIB_VERSION},
              {"nlohmann_json", std::to_string(NLOHMANN_JSON_VERSION_MAJOR) + "." +
                                    std::to_string(NLOHMANN_JSON_VERSION_MINOR) + "." +
                                    std::to_string(NLOHMANN_JSON_VERSION_PATCH)}};
    },
}};

}  // namespace
