# expect-key: (file)
# a file with nothing but comments sets no keys
