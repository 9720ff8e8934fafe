// libFuzzer target: glTF bytes (GLB when they start with the "glTF" magic, JSON otherwise)
// through load_mesh_memory, prepare_mesh and the writer.
#include "fuzz_loader.h"

#include <cstring>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    const bool binary = size >= 4 && std::memcmp(data, "glTF", 4) == 0;
    return smap::fuzz::run_loader(data, size, binary ? smap::io::Format::Glb : smap::io::Format::Gltf);
}
