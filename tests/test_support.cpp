#include "test_support.h"

#include <cstdlib>
#include <sys/stat.h>
#include <unistd.h>

namespace smap::test {

std::string scratch_dir() {
    static const std::string dir = [] {
        const char* base = std::getenv("SMAP_TEST_SCRATCH");
        std::string d = base && *base ? std::string(base) : std::string("/tmp/smap-tests-") + std::to_string(getpid());
        mkdir(d.c_str(), 0755);
        return d;
    }();
    return dir;
}

}  // namespace smap::test
