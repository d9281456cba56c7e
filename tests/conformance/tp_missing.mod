MODULE TpMissingArea
    PROC main()
        VAR num key;
        TPReadFK key, "Pick", "A", "B", "C", "D", "E";
        TPWrite "key=" \Num:=key;
        TPReadFK key, "Pick again", "A", "B", "C", "D", "E";
    ENDPROC
ENDMODULE
