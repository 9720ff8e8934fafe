#include "capi/capi_internal.h"

#include <mutex>
#include <unordered_map>

namespace smap::capi {

namespace {

struct Entry {
    Kind kind;
    std::shared_ptr<void> object;
};

struct Registry {
    std::mutex mutex;
    std::unordered_map<uintptr_t, Entry> entries;
    uintptr_t next_id = 1;
};

Registry& registry() {
    static Registry* instance = new Registry();  // never destroyed: handles may outlive statics
    return *instance;
}

thread_local std::string last_error;

}  // namespace

const char* kind_name(Kind kind) {
    switch (kind) {
        case Kind::Mesh: return "smap_mesh";
        case Kind::Map: return "smap_map";
        case Kind::Decomposition:
            return "smap_decomposition";
        case Kind::VolMap: return "smap_volmap";
        case Kind::Layout: return "smap_layout";
        case Kind::Loops: return "smap_loops";
        case Kind::Signature:
            return "smap_signature";
        case Kind::Representation:
            return "smap_representation";
    }
    return "handle";
}

uintptr_t registry_add(Kind kind, std::shared_ptr<void> object) {
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    const uintptr_t id = r.next_id++;
    r.entries.emplace(id, Entry{kind, std::move(object)});
    return id;
}

std::shared_ptr<void> registry_find(uintptr_t id, Kind kind, const char* argument) {
    if (id == 0) fail(SMAP_ERROR_INVALID_HANDLE, std::string(argument) + " is NULL");
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    auto it = r.entries.find(id);
    if (it == r.entries.end())
        fail(SMAP_ERROR_INVALID_HANDLE, std::string(argument) + " is not a live " + kind_name(kind) +
                                            " (destroyed or never created)");
    if (it->second.kind != kind)
        fail(SMAP_ERROR_INVALID_HANDLE, std::string(argument) + " is a " + kind_name(it->second.kind) + ", not a " +
                                            kind_name(kind));
    return it->second.object;
}

void registry_remove(uintptr_t id, Kind kind) {
    std::shared_ptr<void> doomed;  // released outside the lock
    Registry& r = registry();
    std::lock_guard<std::mutex> lock(r.mutex);
    auto it = r.entries.find(id);
    if (it == r.entries.end() || it->second.kind != kind) return;
    doomed = std::move(it->second.object);
    r.entries.erase(it);
}

void set_last_error(const std::string& message) { last_error = message; }
void clear_last_error() { last_error.clear(); }

}  // namespace smap::capi

using namespace smap;
using namespace smap::capi;

extern "C" {

SMAP_API int32_t smap_version(void) { return SMAP_VERSION_NUMBER; }

SMAP_API const char* smap_last_error(void) { return last_error.c_str(); }

SMAP_API const char* smap_status_string(smap_status status) {
    switch (status) {
        case SMAP_OK: return "ok";
        case SMAP_ERROR_INVALID_ARGUMENT: return "invalid argument";
        case SMAP_ERROR_INVALID_HANDLE: return "invalid handle";
        case SMAP_ERROR_BUFFER_TOO_SMALL: return "buffer too small";
        case SMAP_ERROR_CANCELLED: return "cancelled";
        case SMAP_ERROR_OUT_OF_MEMORY: return "out of memory";
        case SMAP_ERROR_IO: return "input/output error";
        case SMAP_ERROR_UNSUPPORTED_FORMAT: return "unsupported format";
        case SMAP_ERROR_PARSE: return "malformed file";
        case SMAP_ERROR_TRUNCATED: return "truncated file";
        case SMAP_ERROR_EMPTY_MESH: return "empty mesh";
        case SMAP_ERROR_INDEX_OUT_OF_RANGE: return "vertex index out of range";
        case SMAP_ERROR_NON_FINITE_COORDINATE: return "non-finite coordinate";
        case SMAP_ERROR_DEGENERATE_FACE: return "degenerate face";
        case SMAP_ERROR_DUPLICATE_FACE: return "duplicate face";
        case SMAP_ERROR_NON_MANIFOLD_EDGE: return "non-manifold edge";
        case SMAP_ERROR_NON_MANIFOLD_VERTEX: return "non-manifold vertex";
        case SMAP_ERROR_INCONSISTENT_ORIENTATION: return "inconsistent orientation";
        case SMAP_ERROR_NON_ORIENTABLE: return "non-orientable surface";
        case SMAP_ERROR_WRONG_TOPOLOGY: return "wrong topology for this operation";
        case SMAP_ERROR_NOT_CONVERGED: return "did not converge";
        case SMAP_ERROR_NUMERICAL: return "numerical failure";
        case SMAP_ERROR_RANK_DEFICIENT: return "rank-deficient system";
        case SMAP_ERROR_SIZE_MISMATCH: return "size mismatch";
        case SMAP_ERROR_BAD_GEOMETRY: return "unusable geometry";
        case SMAP_ERROR_NOT_BIJECTIVE: return "map not bijective";
        case SMAP_ERROR_INTERNAL: return "internal error";
        case SMAP_STATUS_MAX_ENUM: break;
    }
    return "unknown status";
}

}  // extern "C"
