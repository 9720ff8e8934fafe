// smap convert IN OUT [--repair]: rewrite a mesh in another format, chosen by extension.
//
// The mesh is validated on the way (the library accepts nothing else), and without --repair
// nothing is changed: vertices and faces keep their order, so IN and OUT compare element by
// element. With --repair the report says what changed.
#include "commands.h"
#include "mesh_input.h"

#include "core/error.h"
#include "io/io.h"

#include <cstdio>

namespace smap::cli {

namespace {

int run_convert(const Args& arguments) {
    Args args = arguments;
    const MeshOptions options = take_mesh_options(args);
    reject_unknown_options(args);
    if (args.size() != 2) fail(SMAP_ERROR_INVALID_ARGUMENT, "expected IN and OUT, got " + std::to_string(args.size()) +
                                              " arguments (usage: smap convert IN OUT [--repair])");
    const std::string& in = args[0];
    const std::string& out = args[1];
    // Checked before loading, so a typo in OUT does not cost a long parse.
    io::format_from_path(in);
    const io::Format out_format = io::format_from_path(out);

    std::string repair_report;
    const Mesh mesh = load_valid_mesh(in, options, &repair_report);
    io::save_mesh(mesh, out);

    if (!repair_report.empty()) {
        std::fputs(repair_report.c_str(), stdout);
        if (repair_report.back() != '\n') std::fputc('\n', stdout);
    }
    std::printf("%s -> %s (%s): %d vertices, %d faces%s%s\n", in.c_str(), out.c_str(), io::format_name(out_format),
                mesh.vertex_count(), mesh.face_count(), mesh.uvs() ? ", uvs" : "",
                mesh.base_color_texture ? ", texture" : "");
    return 0;
}

const Registrar convert_command({
    "convert",
    std::string("convert IN OUT ") + kMeshOptionsUsage,
    "convert a mesh between .obj .off .ply .gltf .glb, keeping vertex and face order",
    run_convert,
});

}  // namespace

}  // namespace smap::cli
