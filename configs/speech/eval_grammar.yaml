environment: {plugin: cleaning_table}
recognizer: {plugin: speech_grammar}
bank: banks/speech/manifest.csv
