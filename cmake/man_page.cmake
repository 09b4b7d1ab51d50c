# man_page.cmake: writes gltutor.1 (and gltutor.1.gz, for installing) with help2man from the
# program's own --help and --version. Run as
#   cmake -DHELP2MAN=... -DPROGRAM=.../gltutor -DINCLUDE=app/gltutor.h2m -DOUT=.../gltutor.1 -P man_page.cmake
#
# help2man reads CLI11's "Subcommands:" list as a subsection of OPTIONS; a manual has them in a
# section of their own, SUBCOMMANDS, as git(1) and apt(8) do. Nothing else is changed.
execute_process(
  COMMAND ${HELP2MAN} --no-info --section=1 --source=gltutor
          "--name=an interactive tutor for the OpenGL fixed-function lighting model"
          --include=${INCLUDE} --output=${OUT}.tmp ${PROGRAM}
  RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "help2man failed on ${PROGRAM} (status ${status})")
endif()
file(READ ${OUT}.tmp page)
file(REMOVE ${OUT}.tmp)
set(heading ".SS \"Subcommands:\"")
string(FIND "${page}" "${heading}" at)
if(at EQUAL -1)
  message(FATAL_ERROR "gltutor --help lists no \"Subcommands:\"; the manual would have none")
endif()
string(REPLACE "${heading}" ".SH SUBCOMMANDS" page "${page}")
file(WRITE ${OUT} "${page}")
execute_process(COMMAND gzip -9 -n -c ${OUT} OUTPUT_FILE ${OUT}.gz RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "gzip ${OUT} failed")
endif()
