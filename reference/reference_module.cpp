// libzbuf-reference.so's entry point: the OSMesa backend (osmesa_reference.cpp, linked into
// the module) for reference_loader.cpp, which opens the module at the first reference call.
// A backend that cannot start (no OSMesa context) comes back as its message, so that no
// exception crosses the module's edge here; the backend's own calls may throw
// ReferenceError, which the caller catches by its name as with any shared library.
#include <string>

#include "reference/osmesa_reference.h"

extern "C" __attribute__((visibility("default"))) zbuf::ReferenceBackend* zbuf_reference_backend_v1(
    zbuf::ReferenceDriver driver, std::string* error) {
  try {
    return &zbuf::osmesaBackend(driver);
  } catch (const std::exception& e) {
    *error = e.what();
  } catch (...) {
    *error = "unknown error";
  }
  return nullptr;
}
