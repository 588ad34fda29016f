# expect: duraton_s: unknown key; expected one of name,
name: bad
duraton_s: 2
