"""pytest set-up: the package under test is the checkout's python/smap unless SMAP_TEST_INSTALLED=1
(then whatever PYTHONPATH names, e.g. an install prefix). The library: SMAP_LIBRARY, else the
package's own search (the checkout's build-release/libsmap.so)."""
import os
import sys

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
if os.environ.get("SMAP_TEST_INSTALLED") != "1":
    sys.path.insert(0, os.path.join(ROOT, "python"))
