"""Second implementations kept only to check the product against (test oracles)."""
