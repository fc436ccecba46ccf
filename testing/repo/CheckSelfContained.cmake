# ctest repo.self_contained: no file of the repository may refer to the developers' "shared"
# folder one level above the project, which a user's clone does not have. Run with
# -DROOT=<source dir>. The regex is written so that this script does not match itself.
set(pattern "[.][.]/shared")
file(GLOB_RECURSE candidates LIST_DIRECTORIES false RELATIVE "${ROOT}"
  "${ROOT}/*.txt" "${ROOT}/*.cmake" "${ROOT}/*.sh" "${ROOT}/*.py" "${ROOT}/*.cpp" "${ROOT}/*.h"
  "${ROOT}/*.md" "${ROOT}/*.xml" "${ROOT}/*.json" "${ROOT}/run")
set(offenders "")
foreach(f IN LISTS candidates)
  # Build trees and git metadata are not the repository's sources.
  if(f MATCHES "^(build[^/]*|\\.git)/" OR f MATCHES "/CMakeFiles/")
    continue()
  endif()
  file(STRINGS "${ROOT}/${f}" hits REGEX "${pattern}")
  foreach(h IN LISTS hits)
    list(APPEND offenders "${f}: ${h}")
  endforeach()
endforeach()
if(offenders)
  list(JOIN offenders "\n  " text)
  message(FATAL_ERROR "files refer to the shared folder one level up, which a clone does not have:\n  ${text}")
endif()
list(LENGTH candidates n)
message(STATUS "self-contained: ${n} files, none refers to the shared folder")
