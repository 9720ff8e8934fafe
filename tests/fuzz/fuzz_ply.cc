// libFuzzer target: PLY bytes through load_mesh_memory, prepare_mesh and the writer.
#include "fuzz_loader.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
    return smap::fuzz::run_loader(data, size, smap::io::Format::Ply);
}
