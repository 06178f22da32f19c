# Integration tests that span stages live here (see tests/README.md).
