# Loaded by project() (CMAKE_USER_MAKE_RULES_OVERRIDE) after the compiler's defaults and before
# the cache entries are made from them: Release is -O2, as the project's default that a user's
# -DCMAKE_CXX_FLAGS_RELEASE=... (or an existing cache) still overrides. GCC 12's -O3 reports
# -Wstringop-overflow and -Wrestrict inside libstdc++'s inlined algorithms on correct code (false
# positives fixed in GCC 13). rt_reference alone is built at -O3 (its CMakeLists.txt: measured,
# and warning-free); docs/PERFORMANCE.md says which figures were measured how.
set(CMAKE_C_FLAGS_RELEASE_INIT "-O2 -DNDEBUG")
set(CMAKE_CXX_FLAGS_RELEASE_INIT "-O2 -DNDEBUG")
