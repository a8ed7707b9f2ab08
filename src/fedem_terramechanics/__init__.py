"""Python helpers of fedem_terramechanics: what the example controllers and tools share.

The package's messages and services are generated into the same package (fedem_terramechanics.msg,
fedem_terramechanics.srv)."""
