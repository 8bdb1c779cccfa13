#include "cli/symbol_probe.h"

#include <dlfcn.h>

#include <cstdlib>

namespace cdsp::program {

std::string LibraryServingSymbol(const char* symbol) {
  void* address = ::dlsym(RTLD_DEFAULT, symbol);
  Dl_info info;
  if (address == nullptr || ::dladdr(address, &info) == 0 ||
      info.dli_fname == nullptr) {
    return "";
  }
  // dladdr names the object as it was loaded; resolve links to the file.
  char* real = ::realpath(info.dli_fname, nullptr);
  std::string name = real != nullptr ? real : info.dli_fname;
  std::free(real);
  return name;
}

}  // namespace cdsp::program
