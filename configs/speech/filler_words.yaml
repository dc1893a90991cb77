# The filler of speech_grammar's grammar (docs/speech.md, "Saying no"): frequent English
# words, any number of them in a row, as an alternative to the sentence list, so that
# speech outside the list can be decoded as something else than a sentence (then no
# label). Fry's first hundred instant words, the most frequent words of English reading
# material; speech_grammar drops those that occur in an advice sentence, so the filler
# cannot take an advice sentence's words.
filler: [the, of, and, a, to, in, is, you, that, it, he, was, for, on, are, as, with, his,
         they, I, at, be, this, have, from, or, one, had, by, word, but, not, what, all,
         were, we, when, your, can, said, there, use, an, each, which, she, do, how, their,
         if, will, up, other, about, out, many, then, them, these, so, some, her, would,
         make, like, him, into, time, has, look, two, more, write, go, see, number, no, way,
         could, people, my, than, first, water, been, call, who, oil, its, now, find, long,
         down, day, did, get, come, made, may, part]
