<grid></grid>
