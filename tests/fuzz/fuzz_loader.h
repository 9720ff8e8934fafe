// The body shared by the libFuzzer targets: load bytes as one format, validate like every entry
// point does, and when the mesh is valid, write it in the same format and read that back.
//
// smap::Error is the only exception a loader, validator or writer may throw on bad input;
// anything else escapes LLVMFuzzerTestOneInput and libFuzzer reports it, as it does crashes,
// sanitizer findings, leaks and time-outs. A valid mesh that its own writer's output cannot
// reload is a finding too (abort), and so is one that reloads invalid from OBJ, OFF or PLY,
// which store positions exactly (glTF's floats may collapse distinct positions).
#pragma once

#include "core/error.h"
#include "io/io.h"
#include "mesh/validation.h"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace smap::fuzz {

inline int run_loader(const uint8_t* data, size_t size, io::Format format) {
    Mesh mesh;
    try {
        mesh = prepare_mesh(io::load_mesh_memory(data, size, format), MeshOptions{});
    } catch (const Error&) {
        return 0;
    }
    std::vector<uint8_t> written;
    try {
        written = io::save_mesh_memory(mesh, format);
    } catch (const Error&) {
        return 0;  // e.g. coordinates beyond the float range glTF stores
    }
    try {
        const Mesh again = io::load_mesh_memory(written.data(), written.size(), format);
        if (again.face_count() != mesh.face_count()) {
            std::fprintf(stderr, "re-read %d faces of %d\n", again.face_count(), mesh.face_count());
            std::abort();
        }
        if (format != io::Format::Gltf && format != io::Format::Glb) prepare_mesh(again, MeshOptions{});
    } catch (const Error& e) {
        std::fprintf(stderr, "smap could not re-read its own %s output: %s\n", io::format_name(format), e.what());
        std::abort();
    }
    return 0;
}

}  // namespace smap::fuzz
