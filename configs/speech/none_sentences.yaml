# What a person says near the robot that is no advice (class none in a bank, docs/speech.md,
# "Saying no"): tools/make_speech_bank --none N has every speaker say N of them. None uses a
# word of the advice sentences (configs/speech/sentences.yaml), so that a recogniser that
# labels one has matched speech outside its sentence list.
none: [what time is it, that looks nice, hello there, I think so, can you hear me,
       where are my keys, nice weather today, let me think, thank you very much,
       how are you doing, that is interesting, I am hungry]
