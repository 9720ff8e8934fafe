// Options defaults across header versions: the header's smap_*_options_default passes the
// caller's sizeof to the _sized call, which writes exactly that many bytes, so a program built
// with an older, shorter struct is never written past its end by a newer library.
#include <doctest.h>

#include <smap.h>

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <type_traits>
#include <vector>

namespace {

constexpr unsigned char kUntouchedByte = 0xAB;

// The 0.1 smap_map_options: everything before the method field; 0.2's and 0.3's, before the
// pairing.
constexpr size_t kMapOptionsSize_0_1 = offsetof(smap_map_options, method);
constexpr size_t kMapOptionsSize_0_3 = offsetof(smap_map_options, pairing);
// smap_signature_distance_options as first released, before the metric.
constexpr size_t kSignatureDistanceOptionsSize_0_4_0 = offsetof(smap_signature_distance_options, metric);

template <class Options>
void check_sized_equals_plain(smap_status (*plain)(Options*), smap_status (*sized)(Options*, size_t)) {
    Options a, b;
    std::memset(&a, 0, sizeof a);
    std::memset(&b, 0, sizeof b);
    REQUIRE((plain)(&a) == SMAP_OK);
    REQUIRE(sized(&b, sizeof b) == SMAP_OK);
    CHECK(a.struct_size == sizeof(Options));
    CHECK(std::memcmp(&a, &b, sizeof a) == 0);
}

// A struct that grew after its plain call shipped: the plain call (which programs built with
// that older header use) writes the struct as it was then, `first_size` bytes and no more, the
// same bytes as _sized at that size.
template <class Options>
void check_plain_writes_its_first_size(smap_status (*plain)(Options*), smap_status (*sized)(Options*, size_t),
                                       size_t first_size) {
    REQUIRE(first_size < sizeof(Options));
    std::vector<unsigned char> a(sizeof(Options) + 16, kUntouchedByte), b(a);
    REQUIRE((plain)(reinterpret_cast<Options*>(a.data())) == SMAP_OK);
    REQUIRE(sized(reinterpret_cast<Options*>(b.data()), first_size) == SMAP_OK);
    CHECK(reinterpret_cast<Options*>(a.data())->struct_size == first_size);
    CHECK(std::memcmp(a.data(), b.data(), a.size()) == 0);
    size_t touched = 0;
    for (size_t i = first_size; i < a.size(); ++i) touched += a[i] != kUntouchedByte;
    CHECK(touched == 0);
}

}  // namespace

TEST_SUITE("capi") {
    TEST_CASE("the header's options_default passes its own size, and _sized writes no more than that") {
        smap_map_options through_macro;
        REQUIRE(smap_map_options_default(&through_macro) == SMAP_OK);
        CHECK(through_macro.struct_size == sizeof(smap_map_options));

        // An 0.1 caller's struct sits in a larger buffer: the bytes after it must stay as they were.
        std::vector<unsigned char> buffer(sizeof(smap_map_options) + 32, kUntouchedByte);
        auto* old = reinterpret_cast<smap_map_options*>(buffer.data());
        REQUIRE(smap_map_options_default_sized(old, kMapOptionsSize_0_1) == SMAP_OK);
        CHECK(old->struct_size == kMapOptionsSize_0_1);
        CHECK(old->sphere_method == through_macro.sphere_method);
        size_t touched = 0;
        for (size_t i = kMapOptionsSize_0_1; i < buffer.size(); ++i) touched += buffer[i] != kUntouchedByte;
        CHECK(touched == 0);
    }

    TEST_CASE("the structs of the release before the surgery points and the guides are filled to their size") {
        // The map options before `surgery`, `pants_relaxation_iterations` and
        // `source_decomposition`, the decomposition options before `guide_cycles`: each
        // default_sized call at that size writes that much and no more.
        const auto check_prefix = [](auto* options, size_t size, auto sized) {
            using Options = std::remove_pointer_t<decltype(options)>;
            std::vector<unsigned char> buffer(sizeof(Options) + 16, kUntouchedByte);
            auto* old = reinterpret_cast<Options*>(buffer.data());
            REQUIRE(sized(old, size) == SMAP_OK);
            CHECK(old->struct_size == size);
            size_t touched = 0;
            for (size_t i = size; i < buffer.size(); ++i) touched += buffer[i] != kUntouchedByte;
            CHECK(touched == 0);
        };
        check_prefix(static_cast<smap_map_options*>(nullptr), offsetof(smap_map_options, surgery),
                     smap_map_options_default_sized);
        check_prefix(static_cast<smap_map_options*>(nullptr), offsetof(smap_map_options, pants_relaxation_iterations),
                     smap_map_options_default_sized);
        check_prefix(static_cast<smap_map_options*>(nullptr), offsetof(smap_map_options, source_decomposition),
                     smap_map_options_default_sized);
        check_prefix(static_cast<smap_decomposition_options*>(nullptr),
                     offsetof(smap_decomposition_options, guide_cycles), smap_decomposition_options_default_sized);
    }

    TEST_CASE("a size no header ever had is refused and nothing is written") {
        std::vector<unsigned char> buffer(sizeof(smap_map_options), kUntouchedByte);
        auto* options = reinterpret_cast<smap_map_options*>(buffer.data());
        CHECK(smap_map_options_default_sized(options, 12) == SMAP_ERROR_INVALID_ARGUMENT);
        CHECK(std::string(smap_last_error()).find("struct_size 12") != std::string::npos);
        CHECK(smap_volmap_options_default_sized(nullptr, sizeof(smap_volmap_options)) == SMAP_ERROR_INVALID_ARGUMENT);
        // A later field's offset is no release's size of the volume options either.
        CHECK(smap_volmap_options_default_sized(reinterpret_cast<smap_volmap_options*>(buffer.data()),
                                                offsetof(smap_volmap_options, method)) == SMAP_ERROR_INVALID_ARGUMENT);
        size_t touched = 0;
        for (unsigned char byte : buffer) touched += byte != kUntouchedByte;
        CHECK(touched == 0);
    }

    TEST_CASE("the plain defaults of structs that grew write them as their first header had them") {
        check_plain_writes_its_first_size(&(smap_map_options_default), &smap_map_options_default_sized,
                                          kMapOptionsSize_0_3);
        check_plain_writes_its_first_size(&(smap_signature_distance_options_default),
                                          &smap_signature_distance_options_default_sized,
                                          kSignatureDistanceOptionsSize_0_4_0);
    }

    TEST_CASE("every other _sized default at this header's size equals the plain call's") {
        // The parentheses call the exported functions, not the header's macros.
        check_sized_equals_plain(&(smap_mesh_options_default), &smap_mesh_options_default_sized);
        check_sized_equals_plain(&(smap_disk_map_options_default), &smap_disk_map_options_default_sized);
        check_sized_equals_plain(&(smap_sphere_map_options_default), &smap_sphere_map_options_default_sized);
        check_sized_equals_plain(&(smap_annulus_map_options_default), &smap_annulus_map_options_default_sized);
        check_sized_equals_plain(&(smap_harmonic_map_options_default), &smap_harmonic_map_options_default_sized);
        check_sized_equals_plain(&(smap_uniformization_options_default), &smap_uniformization_options_default_sized);
        check_sized_equals_plain(&(smap_volmap_options_default), &smap_volmap_options_default_sized);
        check_sized_equals_plain(&(smap_volmap_measure_options_default), &smap_volmap_measure_options_default_sized);
        check_sized_equals_plain(&(smap_signature_options_default), &smap_signature_options_default_sized);
        check_sized_equals_plain(&(smap_shape_distance_options_default), &smap_shape_distance_options_default_sized);
    }
}
