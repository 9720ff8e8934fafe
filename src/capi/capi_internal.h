// smap C ABI internals: the handle registry, the catch-all wrapper, and argument checks that
// every src/capi/*.cpp file uses. Nothing here is visible outside the library.
//
// Handles are not addresses: each object gets a fresh 64-bit (32-bit on wasm) id that is never
// reused, and the public handle is that id cast to the opaque pointer type. A destroyed handle
// therefore stays invalid forever instead of aliasing a later object, and a forged or stale
// pointer is never dereferenced. The registry is the library's only process-wide state; it
// holds no settings, only ownership, behind a mutex.
#pragma once

#include "conformal/sphere_map.h"
#include "core/error.h"

#include <smap.h>

#include <cstdint>
#include <cstring>
#include <initializer_list>
#include <memory>
#include <new>
#include <string>
#include <vector>

namespace smap::pants {
struct DecompositionOptions;
}

namespace smap::capi {

// The library's decomposition options from the caller's struct (NULL: the defaults), checked;
// `what` names it in messages ("options", "options.source_decomposition"). In capi_pants.cpp.
pants::DecompositionOptions decomposition_options_of(const smap_decomposition_options* options, const char* what);

enum class Kind : uint32_t {
    Mesh = 1,
    Map = 2,
    Decomposition = 3,
    VolMap = 4,
    Layout = 5,
    Loops = 6,
    Signature = 7,
    Representation = 8
};

const char* kind_name(Kind kind);

// Registry primitives (type-erased; use the typed helpers below).
uintptr_t registry_add(Kind kind, std::shared_ptr<void> object);
std::shared_ptr<void> registry_find(uintptr_t id, Kind kind, const char* argument);
void registry_remove(uintptr_t id, Kind kind);

template <class Handle, class T>
Handle* make_handle(Kind kind, std::unique_ptr<T> object) {
    return reinterpret_cast<Handle*>(registry_add(kind, std::shared_ptr<void>(std::move(object))));
}

// Returns the object behind a handle, or throws SMAP_ERROR_INVALID_HANDLE naming `argument`.
template <class T, class Handle>
T& resolve(const Handle* handle, Kind kind, const char* argument = "handle") {
    auto object = registry_find(reinterpret_cast<uintptr_t>(handle), kind, argument);
    return *static_cast<T*>(object.get());
}

template <class Handle>
void destroy_handle(Handle* handle, Kind kind) {
    if (handle) registry_remove(reinterpret_cast<uintptr_t>(handle), kind);
}

void set_last_error(const std::string& message);
void clear_last_error();

// Runs body; maps every exception to a status and the thread-local message. Nothing escapes.
template <class F>
smap_status guarded(F&& body) noexcept {
    try {
        body();
        clear_last_error();
        return SMAP_OK;
    } catch (const Error& e) {
        set_last_error(e.what());
        return e.status();
    } catch (const std::bad_alloc&) {
        set_last_error("out of memory");
        return SMAP_ERROR_OUT_OF_MEMORY;
    } catch (const std::exception& e) {
        set_last_error(std::string("internal error: ") + e.what());
        return SMAP_ERROR_INTERNAL;
    } catch (...) {
        set_last_error("internal error: unknown exception");
        return SMAP_ERROR_INTERNAL;
    }
}

template <class T>
void require_pointer(const T* p, const char* name) {
    if (!p) fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(name) + " is NULL");
}

inline void require_capacity(size_t capacity, size_t needed, const char* what) {
    if (capacity < needed)
        fail(SMAP_ERROR_BUFFER_TOO_SMALL, std::string(what) + ": capacity " + std::to_string(capacity) +
                                              " is smaller than the " + std::to_string(needed) + " elements needed");
}

// Options structs start with struct_size (the header's conventions): a size this library does not
// know means the caller was compiled against another header, so no field of it can be trusted.
// Only this release's size is known yet; a release that adds fields also accepts the sizes of
// earlier headers and gives the fields they lack their defaults.
template <class Options>
const Options* checked_options(const Options* options, const char* type_name) {
    if (options && options->struct_size != sizeof(Options))
        fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(type_name) + ".struct_size is " +
                                              std::to_string(options->struct_size) + ", but this library's " +
                                              type_name + " has " + std::to_string(sizeof(Options)) +
                                              " bytes: fill it with " + type_name + "_default before setting fields");
    return options;
}

// The caller's options, checked, or for NULL the defaults. `earlier_sizes` are the sizes of the
// struct in earlier headers: such a caller's fields are copied and the ones its header lacks
// keep their defaults.
template <class Options>
Options options_or_default(const Options* options, smap_status (*make_default)(Options*), const char* type_name,
                           std::initializer_list<size_t> earlier_sizes = {}) {
    Options o;
    make_default(&o);
    if (!options) return o;
    for (size_t size : earlier_sizes)
        if (options->struct_size == size && size < sizeof(Options)) {
            std::memcpy(static_cast<void*>(&o), options, size);
            o.struct_size = sizeof(Options);
            return o;
        }
    if (checked_options(options, type_name)) o = *options;
    return o;
}

// smap_*_options_default_sized: the defaults of the struct as the caller's header has it, `size`
// bytes (this library's size or one of `earlier_sizes`, the struct's sizes in earlier headers);
// nothing beyond them is written. make_default, the plain smap_*_options_default, fills this
// library's whole struct, which is smap 0.2's; when a field is added it must go on writing 0.2's
// size, because programs built with earlier headers call it.
template <class Options>
smap_status default_options_sized(Options* options, size_t size, smap_status (*make_default)(Options*),
                                  const char* type_name, std::initializer_list<size_t> earlier_sizes = {}) {
    return guarded([&] {
        require_pointer(options, "options");
        bool known = size == sizeof(Options);
        for (size_t s : earlier_sizes) known = known || (s == size && s < sizeof(Options));
        if (!known)
            fail(SMAP_ERROR_INVALID_ARGUMENT, std::string(type_name) + ": struct_size " + std::to_string(size) +
                                                  " is not the size of this struct in any header (this library's is " +
                                                  std::to_string(sizeof(Options)) + ")");
        Options full;
        const smap_status status = make_default(&full);
        if (status != SMAP_OK) fail(status, "the defaults of " + std::string(type_name) + " failed");
        full.struct_size = size;
        std::memcpy(static_cast<void*>(options), &full, size);
    });
}

// The start of every *_options_default: all fields zero, struct_size set.
template <class Options>
void start_options(Options* options) {
    require_pointer(options, "options");
    *options = Options{};
    options->struct_size = sizeof(Options);
}

// A product returned by the two-call pattern (a size query with dst NULL, then the copy): it is
// kept on its handle between the two calls, so the work is done once. `key` names the call and
// every argument that changes the product (and the handle's state, where it can change); a
// copy into a large enough buffer releases it.
struct PendingBytes {
    std::string key;
    std::vector<uint8_t> bytes;
};

template <class Make>
void deliver_pending(PendingBytes& pending, const std::string& key, Make&& make, void* dst, size_t capacity,
                     size_t* out_size) {
    require_pointer(out_size, "out_size");
    if (pending.key != key || pending.bytes.empty()) {
        pending.bytes.clear();
        pending.key.clear();
        pending.bytes = make();
        pending.key = key;
    }
    *out_size = pending.bytes.size();
    if (!dst) return;
    require_capacity(capacity, pending.bytes.size(), "dst");
    std::memcpy(dst, pending.bytes.data(), pending.bytes.size());
    pending = PendingBytes{};
}

// The C codes of the sphere methods (SMAP_SPHERE_*) both ways: one table for the sphere map and
// the surface maps. `what` names the option in the message that refuses an unknown code.
conformal::SphereMethod sphere_method_of_code(int code, const char* what);
int sphere_method_code(const std::string& method_name);

}  // namespace smap::capi
