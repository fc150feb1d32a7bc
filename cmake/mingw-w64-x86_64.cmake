# Cross-compilation to 64-bit Windows with Debian's MinGW-w64 (binaries/win64).
#
# The posix thread model (g++-mingw-w64-x86-64-posix): with GCC 12, as in
# Debian 12, only that model has std::thread, std::mutex and thread-safe
# statics through winpthread; the win32 model lacks them. The library links
# libstdc++, libgcc and winpthread statically, so the DLL needs nothing a
# Windows installation lacks.
set(CMAKE_SYSTEM_NAME Windows)
set(CMAKE_SYSTEM_PROCESSOR x86_64)

set(TB_MINGW_PREFIX x86_64-w64-mingw32)
set(CMAKE_C_COMPILER ${TB_MINGW_PREFIX}-gcc-posix)
set(CMAKE_CXX_COMPILER ${TB_MINGW_PREFIX}-g++-posix)
set(CMAKE_RC_COMPILER ${TB_MINGW_PREFIX}-windres)

set(CMAKE_FIND_ROOT_PATH /usr/${TB_MINGW_PREFIX})
set(CMAKE_FIND_ROOT_PATH_MODE_PROGRAM NEVER)   # build tools (Python) come from the host
set(CMAKE_FIND_ROOT_PATH_MODE_LIBRARY ONLY)
set(CMAKE_FIND_ROOT_PATH_MODE_INCLUDE ONLY)
# Eigen is header-only: the host's CMake package (Eigen3_DIR) serves both builds.
set(CMAKE_FIND_ROOT_PATH_MODE_PACKAGE BOTH)
