# placeholder: sources of this layer are added here
