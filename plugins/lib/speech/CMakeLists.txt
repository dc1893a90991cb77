# What the speech recognisers share (WAV reading, the pocketsphinx
# decoder, phonemes, the sentence list). A shared library, so that both speech
# plugins use one lock around espeak-ng's global state.
find_package(PkgConfig REQUIRED)
pkg_check_modules(POCKETSPHINX REQUIRED pocketsphinx sphinxbase)
# speexdsp's preprocessor: the optional noise-suppression front end (denoise.h).
pkg_check_modules(SPEEXDSP REQUIRED IMPORTED_TARGET speexdsp)
# Debian's sphinxbase.pc names /usr/include/sphinxbase, which does not exist (the
# headers are under the multiarch folder): keep the folders that do.
set(pocketsphinx_includes "")
foreach(dir IN LISTS POCKETSPHINX_INCLUDE_DIRS)
  if(EXISTS ${dir})
    list(APPEND pocketsphinx_includes ${dir})
  endif()
endforeach()
find_library(ESPEAK_NG_LIBRARY espeak-ng REQUIRED)
irl_add_plugin_library(speech SHARED
                       SOURCES wav.cpp phonemes.cpp sentences.cpp decoder.cpp docks.cpp denoise.cpp
                               heard_takes.cpp teacher_templates.cpp mixture_weights.cpp program.cpp
                               acoustic_adaptation.cpp adaptation.cpp speech_recognizer.cpp
                               speech_stream.cpp filler.cpp yaml_file.cpp
                       LIBRARIES fmt::fmt
                       PRIVATE_LIBRARIES ${POCKETSPHINX_LINK_LIBRARIES} ${IRL_YAML_CPP} ${ESPEAK_NG_LIBRARY}
                                         PkgConfig::SPEEXDSP)
target_include_directories(irl_speech SYSTEM PRIVATE ${pocketsphinx_includes})
