# The -march setting that every Quicksand library and plugin is compiled with. It is part of the
# plugin build tag (core/include/quicksand/abi.hpp), so a plugin built with other flags is refused.
if(QUICKSAND_NATIVE)
  set(QUICKSAND_MARCH "native")
else()
  set(QUICKSAND_MARCH "x86-64")
endif()
set(QUICKSAND_ARCH_FLAGS "-march=${QUICKSAND_MARCH}")
