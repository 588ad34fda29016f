# expect: expected a map of scenario keys
- name: bad
- duration_s: 2
