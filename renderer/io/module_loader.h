// Stage: io. zbuf's optional heavy parts, loaded when first used: PNG and EXR files
// (libzbuf-pngexr.so), every other image through OpenImageIO (libzbuf-imageio.so) and the
// OpenGL reference (libzbuf-reference.so). Linking them into
// the programs made every start pay for loading their libraries (OpenImageIO's hundreds of
// shared objects and Mesa's LLVM, mapped before `zbuf --help` printed a line;
// `scripts/startup-time` measures it), so the programs link small forwarders and open a module
// with dlopen at the first call.
//
// In: a module's file name and the name of its entry point; out: the entry point, or an
// error that names the module, where it was looked for and why it did not load.
#pragma once

#include <stdexcept>
#include <string>

namespace zbuf {

struct ModuleError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// Looks in $ZBUF_MODULE_DIR alone when it is set; else beside an installed program
// (PREFIX/bin/../ZBUF_MODULE_INSTALL_SUBDIR), then in the build tree the program came from.
// A module is opened once per process and stays open.
void* moduleEntry(const std::string& fileName, const char* entryPoint);

// The folder the module would be opened from, without opening it; empty if none holds it.
std::string moduleDirectory(const std::string& fileName);

}  // namespace zbuf
