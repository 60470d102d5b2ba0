# libFuzzer harnesses, one per reader (tests/fuzz/fuzz_reader.cpp; scripts/fuzz.sh runs them, with seeds from
# examples/, tests/data/ and tests/fuzz/seeds/). Configure with clang and -DFLOODLINE_BUILD_FUZZERS=ON; the
# libraries are then built with -fsanitize=fuzzer-no-link,address,undefined,float-cast-overflow
# (CMakeLists.txt at the top) so libFuzzer sees their branches.
set(floodline_fuzz_readers ship stl obj off ply offsets gm_table calibration study)
foreach(reader IN LISTS floodline_fuzz_readers)
  add_executable(fuzz_${reader} fuzz_reader.cpp)
  target_link_libraries(fuzz_${reader} PRIVATE floodline::io)
  target_compile_definitions(fuzz_${reader} PRIVATE FLOODLINE_FUZZ_READER="${reader}"
                             FLOODLINE_EXAMPLES="${PROJECT_SOURCE_DIR}/examples")
  target_link_options(fuzz_${reader} PRIVATE -fsanitize=fuzzer)
endforeach()

# Every input that once crashed a reader (tests/data/fuzz/READER/) is read again by the harness, which
# must now exit 0 on it (libFuzzer runs the given files once each and stops on the first finding).
foreach(reader IN LISTS floodline_fuzz_readers)
  set(dir ${CMAKE_CURRENT_SOURCE_DIR}/../data/fuzz/${reader})
  if(IS_DIRECTORY ${dir})
    file(GLOB inputs ${dir}/*)
    if(inputs)
      add_test(NAME fuzz.regressions.${reader} COMMAND fuzz_${reader} -runs=1 ${inputs})
      set_tests_properties(fuzz.regressions.${reader} PROPERTIES LABELS fuzz)
    endif()
  endif()
endforeach()
