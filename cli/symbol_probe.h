#ifndef CDSP_CLI_SYMBOL_PROBE_H_
#define CDSP_CLI_SYMBOL_PROBE_H_

#include <string>

namespace cdsp::program {

/// The shared object that serves `symbol` in this process, as the dynamic
/// linker resolves it (the first definition in load order), or "" when no
/// loaded object defines it. Used to show which BLAS library CHOLMOD's
/// dense kernels run on.
std::string LibraryServingSymbol(const char* symbol);

}  // namespace cdsp::program

#endif  // CDSP_CLI_SYMBOL_PROBE_H_
