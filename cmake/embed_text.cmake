# Writes OUTPUT, a C++ source defining grainlab::report::FUNCTION(), the text of INPUT (a
# bundled report script) as raw string literals of under 64 kB each (the largest literal C++
# guarantees), joined at run time.
file(READ "${INPUT}" text)
string(FIND "${text}" ")glb\"" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains the raw-string delimiter )glb\"")
endif()
string(TOLOWER "${text}" lower)
string(FIND "${lower}" "</script" clash)
if(NOT clash EQUAL -1)
  message(FATAL_ERROR "${INPUT} contains </script, which would end the page's script element")
endif()
string(LENGTH "${text}" length)
set(chunk 60000)
file(WRITE "${OUTPUT}" "// Generated from the bundled report script at build time; do not edit.\n"
                       "#include \"grainlab/report/report.hpp\"\n\n"
                       "namespace grainlab::report {\n\nconst std::string& ${FUNCTION}() {\n"
                       "    static const char* const pieces[] = {\n")
set(at 0)
while(at LESS length)
  string(SUBSTRING "${text}" ${at} ${chunk} piece)
  file(APPEND "${OUTPUT}" "R\"glb(${piece})glb\",\n")
  math(EXPR at "${at} + ${chunk}")
endwhile()
file(APPEND "${OUTPUT}" "    };\n    static const std::string script = [] {\n"
                        "        std::string s;\n"
                        "        for (const char* p : pieces) s += p;\n"
                        "        return s;\n    }();\n    return script;\n}\n\n"
                        "} // namespace grainlab::report\n")
