# The paper's protocol as a split of the banks (docs/feedback.md, "The teacher split"):
# in every replicate one teacher per modality, a speaker of the speech bank and a
# subject of the gesture bank; the recognisers train on the teacher's first 4 takes of
# each class and the advice is drawn from the teacher's other takes, nobody else's.
# Included after configs/feedback/recorded.yaml, whose recognisers it keeps. Its banks
# have 8 takes of every class per speaker and subject (4 to train, 4 to advise with):
#   tools/make_speech_bank --takes 8 --out banks/speech_teacher
#   tools/make_gesture_bank --takes 8 --out banks/gestures_teacher
feedback:
  split: teacher
  train_per_class: 4
  modalities:
    speech:
      bank: banks/speech_teacher/manifest.csv
    gestures:
      bank: banks/gestures_teacher/manifest.csv
