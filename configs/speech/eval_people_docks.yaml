# speech_docks on the bank "closer to people" (docs/speech.md): tools/make_speech_bank --people
#   irl recognizer eval configs/speech/eval_people_docks.yaml --by voice_family   (or --by noise, --by snr_db)
#   ... recognizer.denoise=true                                                   (the noise-suppression front end)
environment: {plugin: cleaning_table}
recognizer: {plugin: speech_docks}
bank: banks/speech_people/manifest.csv
