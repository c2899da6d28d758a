// zbuf::reference: osmesa_reference.h's functions for programs that load the OpenGL
// reference when they first need it (libzbuf-reference.so, reference_module.cpp).
#include <string>

#include "reference/osmesa_reference.h"
#include "renderer/io/module_loader.h"

namespace zbuf {

ReferenceBackend& osmesaBackend(ReferenceDriver driver) {
  using Entry = ReferenceBackend* (*)(ReferenceDriver, std::string*);
  Entry entry = nullptr;
  try {
    entry = reinterpret_cast<Entry>(moduleEntry("libzbuf-reference.so", "zbuf_reference_backend_v1"));
  } catch (const ModuleError& e) {
    throw ReferenceError(std::string("the OpenGL reference (OSMesa) cannot be loaded: ") + e.what());
  }
  std::string error;
  ReferenceBackend* backend = entry(driver, &error);
  if (!backend) throw ReferenceError(error);
  return *backend;
}

}  // namespace zbuf
