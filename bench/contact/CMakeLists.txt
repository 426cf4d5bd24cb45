# filled in by the contact work
