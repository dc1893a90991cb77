environment: {plugin: cleaning_table}
recognizer: {plugin: speech_docks}
bank: banks/speech/manifest.csv
