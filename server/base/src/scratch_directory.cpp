#include <minder/server/scratch_directory.hpp>

#include <stdlib.h>

#include <stdexcept>

namespace minder::server {

ScratchDirectory::ScratchDirectory(const std::string& prefix) {
  std::string name = (std::filesystem::temp_directory_path() / (prefix + "-XXXXXX")).string();
  if (::mkdtemp(name.data()) == nullptr) throw std::runtime_error("cannot create a temporary directory " + name);
  path_ = name;
}

ScratchDirectory::~ScratchDirectory() {
  std::error_code ignored;  // a directory already gone is fine
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace minder::server
