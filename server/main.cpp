#include <minder/server/log.hpp>

int main() {
  MINDER_LOG(info, "main") << "minderd skeleton";
  return 0;
}
