// hedge
