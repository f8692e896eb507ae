# placeholder: owned by the lighting work
