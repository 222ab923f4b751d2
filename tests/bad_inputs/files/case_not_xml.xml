this is not a case file
