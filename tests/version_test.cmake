file(STRINGS ${HEADER} line REGEX "#define QUADSMC_VERSION_STRING")
if(NOT line MATCHES "\"${VERSION}\"")
  message(FATAL_ERROR "config.hpp says '${line}', the project is ${VERSION}")
endif()
