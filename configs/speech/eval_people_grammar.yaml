# speech_grammar on the bank "closer to people" (docs/speech.md): tools/make_speech_bank --people
#   irl recognizer eval configs/speech/eval_people_grammar.yaml --by voice_family   (or --by noise, --by snr_db)
environment: {plugin: cleaning_table}
recognizer: {plugin: speech_grammar}
bank: banks/speech_people/manifest.csv
