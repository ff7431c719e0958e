# genmodes as CTest cases on a tiny beam (tests/tools/data): a normal run, the
# bad-input cases (exit status, message, nothing written), and the gtest
# program genmodes_test (JSON fields, skip when up to date, --force), which
# needs the program built and its path.
if(NOT TARGET genmodes)
  return()
endif()
set(data ${CMAKE_CURRENT_SOURCE_DIR}/data)
set(out ${CMAKE_CURRENT_BINARY_DIR}/genmodes-out)
set(exe $<TARGET_FILE:genmodes>)

if(TARGET genmodes_test)
  add_dependencies(genmodes_test genmodes)
  target_compile_definitions(genmodes_test PRIVATE GENMODES_EXE="$<TARGET_FILE:genmodes>")
endif()
# hostile_tools_test (issue 14) runs genmodes and mbrun on hostile inputs.
if(TARGET hostile_tools_test AND TARGET mbrun)
  add_dependencies(hostile_tools_test genmodes mbrun)
  target_compile_definitions(hostile_tools_test PRIVATE GENMODES_EXE="$<TARGET_FILE:genmodes>"
                                                       MBRUN_EXE="$<TARGET_FILE:mbrun>")
endif()
# slepc_backend_test (issue 18) runs genmodes with both eigen backends, the SLEPc one under mpirun.
if(TARGET slepc_backend_test)
  add_dependencies(slepc_backend_test genmodes)
  target_compile_definitions(slepc_backend_test PRIVATE GENMODES_EXE="$<TARGET_FILE:genmodes>")
  if(FMBD_HAVE_SLEPC)
    target_compile_definitions(slepc_backend_test PRIVATE FMBD_HAVE_SLEPC=1 MPIEXEC="${FMBD_MPIEXEC}")
  endif()
endif()
# study_test: the study driver's parts (tools/study/) against closed forms.
if(TARGET study_test AND TARGET fmbd_study)
  target_link_libraries(study_test PRIVATE fmbd_study)
endif()
# mbsweep_test (tiny sweep of the pendulum scene) runs the mbsweep program.
if(TARGET mbsweep_test AND TARGET mbsweep)
  add_dependencies(mbsweep_test mbsweep)
  target_compile_definitions(mbsweep_test PRIVATE MBSWEEP_EXE="$<TARGET_FILE:mbsweep>")
endif()

add_test(NAME genmodes.smoke
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|${data}/beam.yaml|-o|${out}/smoke|--force|--json" -DCLEAN=${out}/smoke
                 "-DREGEX=frequencies_hz.*beam\\.pinned-augmented\\.h5" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME genmodes.one_set
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|${data}/beam.yaml|--set|pinned|-o|${out}/one_set|--quiet"
                 -DCLEAN=${out}/one_set "-DREGEX=mode set 'pinned' -> .*beam\\.pinned\\.h5"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME genmodes.bad_flag
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|${data}/beam.yaml|--bogus" -DEXPECT=nonzero
                 "-DREGEX=--bogus" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME genmodes.bad_flag_prints_usage
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|--bogus" -DEXPECT=nonzero "-DREGEX=[Uu]sage"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME genmodes.missing_spec
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|${data}/absent.yaml|-o|${out}/missing" -DEXPECT=nonzero
                 -DCLEAN=${out}/missing -DNO_FILES=${out}/missing "-DREGEX=absent\\.yaml"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME genmodes.unknown_field
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|${data}/bad_unknown_field.yaml|-o|${out}/unknown" -DEXPECT=nonzero
                 -DCLEAN=${out}/unknown -DNO_FILES=${out}/unknown
                 "-DREGEX=bad_unknown_field\\.yaml:16: mode set: unknown field 'modez'"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME genmodes.cutoff_keeps_no_mode
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|${data}/bad_cutoff.yaml|-o|${out}/cutoff" -DEXPECT=nonzero
                 -DCLEAN=${out}/cutoff -DNO_FILES=${out}/cutoff "-DREGEX=no elastic mode below the cutoff"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME genmodes.unknown_set
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|${data}/beam.yaml|--set|cantilever|-o|${out}/unknown_set"
                 -DEXPECT=nonzero -DCLEAN=${out}/unknown_set -DNO_FILES=${out}/unknown_set
                 "-DREGEX=no mode set named 'cantilever'.*pinned, pinned-augmented"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME genmodes.unknown_export
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|${data}/beam.yaml|--export|adams|-o|${out}/unknown_export"
                 -DEXPECT=nonzero -DCLEAN=${out}/unknown_export -DNO_FILES=${out}/unknown_export
                 "-DREGEX=--export.*adams.*mbdyn" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
set_tests_properties(genmodes.unknown_export PROPERTIES TIMEOUT 120)
set_tests_properties(genmodes.smoke genmodes.one_set genmodes.bad_flag genmodes.bad_flag_prints_usage
                     genmodes.missing_spec genmodes.unknown_field genmodes.cutoff_keeps_no_mode genmodes.unknown_set
                     PROPERTIES TIMEOUT 120)

# The examples as CTest cases at reduced size (issue 16 item 4): the SRMS
# locked-joint comparison on the beam models (issue 6 item 4) and Example 2,
# the first-order study (issue 6 item 5), each genmodes then mbsweep on the
# example's study file. spinning_cantilever_test runs genmodes and mbrun on the
# shipped scene (issue 11).
foreach(example srms_comparison_example_test first_order_example_test)
  if(TARGET ${example} AND TARGET mbsweep)
    add_dependencies(${example} genmodes mbsweep)
    target_compile_definitions(${example} PRIVATE GENMODES_EXE="$<TARGET_FILE:genmodes>" MBSWEEP_EXE="$<TARGET_FILE:mbsweep>")
  endif()
endforeach()
if(TARGET spinning_cantilever_test AND TARGET mbrun)
  add_dependencies(spinning_cantilever_test genmodes mbrun)
endif()
# mbsweep checks its report folder before any run (issue 14): a report file
# that is one of the inputs (a histories.csv in the modal folder, given also as
# -o) is refused, not replaced (mbsweep_test covers -o a file).
set(clash ${data}/report_clash)
if(TARGET mbsweep)
  add_test(NAME mbsweep.output_onto_input
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:mbsweep>|${data}/histories.yaml|-m|${clash}|-o|${clash}|--no-plot"
                   -DEXPECT=nonzero "-DREGEX=-o .*report_clash/histories\\.csv: is the input"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
  add_test(NAME mbsweep.modal_dir_missing
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:mbsweep>|${data}/histories.yaml|-m|${out}/none|-o|${out}/sw_none"
                   -DEXPECT=nonzero "-DREGEX=--modal-dir: Directory does not exist: .*none"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
  set_tests_properties(mbsweep.output_onto_input mbsweep.modal_dir_missing PROPERTIES TIMEOUT 60)
endif()
if(TARGET srms_modes_report)
  add_test(NAME srms_modes_report.output_onto_input
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:srms_modes_report>|--specs|${clash}|-o|${clash}"
                   -DEXPECT=nonzero "-DREGEX=-o .*report_clash/modes-report\\.md: is the input"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
  add_test(NAME srms_modes_report.output_is_a_file
           COMMAND ${CMAKE_COMMAND} "-DCMD=$<TARGET_FILE:srms_modes_report>|--specs|${clash}|-o|${data}/beam.yaml"
                   -DEXPECT=nonzero "-DREGEX=-o .*beam\\.yaml: is a file; expected a folder"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
  set_tests_properties(srms_modes_report.output_onto_input srms_modes_report.output_is_a_file PROPERTIES TIMEOUT 60)
endif()

# Issue 17 item 1: a NASTRAN deck as the mesh (fem/fe_deck.hpp), and a deck card refused by name and line.
add_test(NAME genmodes.nastran_deck
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|${data}/deck_beam.yaml|-o|${out}/deck|--force|--json" -DCLEAN=${out}/deck
                 "-DREGEX=deck_beam\\.clamped\\.h5.*frequencies_hz" -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
add_test(NAME genmodes.deck_card_refused
         COMMAND ${CMAKE_COMMAND} "-DCMD=${exe}|${data}/bad_deck.yaml|-o|${out}/bad_deck" -DEXPECT=nonzero
                 -DCLEAN=${out}/bad_deck -DNO_FILES=${out}/bad_deck "-DREGEX=bad_deck\\.bdf:4: CELAS1: card CELAS1 is not supported"
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_run.cmake)
set_tests_properties(genmodes.nastran_deck genmodes.deck_card_refused PROPERTIES TIMEOUT 60)

# The view and export files of genmodes --views / --export mbdyn and mbrun --views,
# read by the readers users have: VTK's, ParaView's and gmsh's Python, a mode and a
# run's frame rendered off screen under Xvfb, the MBDyn file by MBDyn's grammar
# (issue 17 items 2, 3, 5): tests/views/test_views.py.
find_program(FMBD_XVFB_RUN xvfb-run)
find_program(FMBD_PYTHON3 python3 HINTS /usr/bin)
if(TARGET mbrun AND FMBD_XVFB_RUN AND FMBD_PYTHON3)
  add_test(NAME views.python
           COMMAND ${FMBD_XVFB_RUN} -a ${FMBD_PYTHON3} -m pytest -q -p no:cacheprovider
                   ${PROJECT_SOURCE_DIR}/tests/views/test_views.py)
  set_tests_properties(views.python PROPERTIES TIMEOUT 300 ENVIRONMENT
                       "GENMODES_EXE=$<TARGET_FILE:genmodes>;MBRUN_EXE=$<TARGET_FILE:mbrun>;FMBD_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
else()
  message(STATUS "views.python not registered: needs mbrun, xvfb-run and python3 (tools/setup-deps installs them)")
endif()
