# A person's advice (docs/live.md): keys and buttons for the seven classes (confidence
# 1) and speech from the page's microphone, recognised by DOCKS-style matching
# (speech_docks), fused by the paper's rule. Speech is listed first, as in the paper.
feedback:
  delivery: live
  integration: {plugin: cruz2018}
  modalities:
    speech:
      source: microphone
      recognizer: {plugin: speech_docks}
    keyboard:
      source: keys
