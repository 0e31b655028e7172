# Fuzz targets. Every build replays the corpus and the kept crash inputs through each target
# (ctest fuzz_*_replay); with clang and QUADSMC_FUZZ=ON they are also libFuzzer executables:
#   CXX=clang++ cmake -S . -B build-fuzz -DQUADSMC_FUZZ=ON && cmake --build build-fuzz && fuzz/run.sh 60 build-fuzz
set(fuzz_targets cli config trajectory controller c_api batch_resume merge campaign campaign_resume)
foreach(t ${fuzz_targets})
  if(t STREQUAL "controller")
    set(libs quadsmc::quadsmc)
  elseif(t STREQUAL "c_api")
    set(libs quadsmc::c)  # the C API's one source, compiled into the target
  else()
    set(libs quadsmc_sim)
  endif()
  add_executable(fuzz_${t}_replay fuzz_${t}.cpp replay_main.cpp)
  target_link_libraries(fuzz_${t}_replay PRIVATE ${libs} quadsmc_warnings)
  file(GLOB corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${t}/*)
  if(NOT corpus)  # a replay of nothing would pass without running the target
    message(FATAL_ERROR "fuzz/corpus/${t}/ is empty: the replay test of fuzz_${t} needs its corpus")
  endif()
  file(GLOB crashes ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${t}/crash-*)
  set(inputs ${corpus} ${crashes})
  add_test(NAME fuzz_${t}_replay COMMAND fuzz_${t}_replay ${inputs})
  if(QUADSMC_FUZZ)
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE ${libs})
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer)
  endif()
endforeach()
