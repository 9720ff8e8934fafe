#include "mesh/mesh.h"

#include <algorithm>

namespace smap {

Channel& Attributes::add(const std::string& name, int dimension, size_t element_count) {
    remove(name);
    channels_.push_back(Channel{name, dimension, std::vector<float>(element_count * size_t(dimension), 0.0f)});
    return channels_.back();
}

Channel* Attributes::find(const std::string& name) {
    for (auto& c : channels_)
        if (c.name == name) return &c;
    return nullptr;
}

const Channel* Attributes::find(const std::string& name) const {
    for (auto& c : channels_)
        if (c.name == name) return &c;
    return nullptr;
}

void Attributes::remove(const std::string& name) {
    channels_.erase(std::remove_if(channels_.begin(), channels_.end(),
                                   [&](const Channel& c) { return c.name == name; }),
                    channels_.end());
}

Attributes Attributes::gathered(const std::vector<int>& source) const {
    Attributes out;
    for (const auto& c : channels_) {
        Channel n{c.name, c.dimension, std::vector<float>(source.size() * size_t(c.dimension), 0.0f)};
        for (size_t i = 0; i < source.size(); ++i) {
            if (source[i] < 0) continue;
            std::copy_n(c.at(size_t(source[i])), c.dimension, n.at(i));
        }
        out.channels_.push_back(std::move(n));
    }
    return out;
}

void Attributes::append_copy(int source) {
    for (auto& c : channels_) {
        const size_t old_size = c.values.size();
        c.values.resize(old_size + size_t(c.dimension), 0.0f);
        if (source >= 0)
            std::copy_n(c.values.begin() + std::ptrdiff_t(size_t(source) * size_t(c.dimension)), c.dimension,
                        c.values.begin() + std::ptrdiff_t(old_size));
    }
}

static void append_channels(Attributes& dst, size_t dst_count, const Attributes& src, size_t src_count) {
    for (auto& c : dst.channels()) {
        const Channel* o = src.find(c.name);
        c.values.resize((dst_count + src_count) * size_t(c.dimension), 0.0f);
        if (o && o->dimension == c.dimension)
            std::copy(o->values.begin(), o->values.end(),
                      c.values.begin() + std::ptrdiff_t(dst_count * size_t(c.dimension)));
    }
    for (const auto& o : src.channels()) {
        if (dst.find(o.name)) continue;
        Channel& c = dst.add(o.name, o.dimension, dst_count + src_count);
        std::copy(o.values.begin(), o.values.end(), c.values.begin() + std::ptrdiff_t(dst_count * size_t(o.dimension)));
    }
}

void append_mesh(Mesh& mesh, const Mesh& other) {
    const size_t nv = mesh.positions.size(), nc = 3 * mesh.faces.size();
    append_channels(mesh.vertex_attributes, nv, other.vertex_attributes, other.positions.size());
    append_channels(mesh.corner_attributes, nc, other.corner_attributes, 3 * other.faces.size());
    const int offset = int(nv);
    mesh.positions.insert(mesh.positions.end(), other.positions.begin(), other.positions.end());
    for (const Face& f : other.faces) mesh.faces.push_back({f[0] + offset, f[1] + offset, f[2] + offset});
    if (!mesh.base_color_texture) mesh.base_color_texture = other.base_color_texture;
}

}  // namespace smap
