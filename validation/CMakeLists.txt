# validation runners join with the validation issue (CTest label 'validation').
