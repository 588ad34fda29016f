# Found by the model fuzzer: a stray comma where a document's first value belongs made yaml-cpp 0.7's LoadAll
# loop for ever, taking memory; the reader now counts the documents itself, two at most.
  , from which Ch VI designs K_DB
format: stc-model-1
