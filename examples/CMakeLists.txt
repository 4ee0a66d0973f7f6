# examples are also built in CI as an external project against the installed package
